#pragma once
// The .glb container, checked before tinygltf reads it (internal to render/scene): the 12-byte
// header (magic, version 2, a length within the bytes given), a JSON chunk first, then an
// optional BIN chunk whose header and data lie inside that length. tinygltf 2.7 leaves the
// BIN chunk's own 8-byte header out of its bounds check and would read past the end of a
// truncated file, and it copies the whole BIN chunk into every buffer that has no uri, so a
// small file listing many such buffers could make it allocate without bound: more than one
// buffer without a uri is refused here (glTF allows only buffer 0 to use the BIN chunk), and so
// is one with a byteLength of 0, on which tinygltf 2.7 throws.

#include "render/scene/gltf_context.h"

#include <vector>

namespace cliphud::gltf {

void checkGlbContainer(const ImportContext& ctx, const std::vector<unsigned char>& bytes);

} // namespace cliphud::gltf
