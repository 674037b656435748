#pragma once
// The bundled scene shown when the user names none: a straight two-lane road at dusk with
// vehicles, lamp posts and roadside blocks, built in code so the binary needs no asset files.

#include "render/scene/scene.h"

namespace cliphud {

Scene makeDefaultScene();

} // namespace cliphud
