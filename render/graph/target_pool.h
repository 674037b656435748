#pragma once
// The GPU textures behind a frame graph's transient targets. A target is taken from the pool at
// its first use in a frame and given back after its last use, so later passes of the same
// frame reuse it; at the end of a frame, textures nobody used are destroyed, so turning an
// effect off frees its memory one frame later and a scene that never needs an effect never
// allocates for it.

#include "render/gl/framebuffer.h"
#include "render/gl/texture.h"
#include "render/graph/texture_desc.h"

#include <map>
#include <memory>
#include <vector>

namespace cliphud {

class TargetPool {
public:
    // A texture of this description, not in use by anyone else until release().
    const gl::Texture& acquire(const TextureDesc& desc);
    void release(const gl::Texture& texture);
    // Destroys textures not acquired since the previous endFrame().
    void endFrame();

    // A framebuffer over these attachments (names of textures from this pool, or 0).
    GLuint framebuffer(const std::vector<const gl::Texture*>& colours, const gl::Texture* depth);

    std::size_t byteSize() const;

private:
    struct Entry {
        std::unique_ptr<gl::Texture> texture;
        TextureDesc desc;
        bool inUse = false;
        bool usedThisFrame = false;
    };
    std::vector<Entry> mEntries;
    std::map<std::vector<GLuint>, gl::Framebuffer> mFramebuffers;
};

} // namespace cliphud
