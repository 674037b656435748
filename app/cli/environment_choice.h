#pragma once
// `--env FILE.hdr` on view, render and info: the environment image that image-based lighting
// uses (env.source=file), read once at start.

#include "app/cli/command_line.h"
#include "render/float_image.h"
#include "render/settings.h"

#include <memory>
#include <vector>

namespace cliphud {

// `options` with --env appended, for a command's option list.
std::vector<OptionSpec> withEnvironmentOption(std::vector<OptionSpec> options);

// The --env image (null without the option), and env.source=file in settings (after --set, so
// the explicit option wins). A bad file throws BadInputError (exit code 3).
std::shared_ptr<const FloatImage> applyEnvironmentOption(const CommandLine& commandLine,
                                                         Settings& settings);

} // namespace cliphud
