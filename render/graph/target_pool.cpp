#include "render/graph/target_pool.h"

#include "render/gl/gl_error.h"

#include <algorithm>

namespace cliphud {

const gl::Texture& TargetPool::acquire(const TextureDesc& desc) {
    for (Entry& e : mEntries) {
        if (!e.inUse && e.desc == desc) {
            e.inUse = true;
            e.usedThisFrame = true;
            return *e.texture;
        }
    }
    Entry e;
    e.texture = std::make_unique<gl::Texture>(desc.format, desc.width, desc.height, desc.samples,
                                              desc.levels);
    e.desc = desc;
    e.inUse = true;
    e.usedThisFrame = true;
    mEntries.push_back(std::move(e));
    return *mEntries.back().texture;
}

void TargetPool::release(const gl::Texture& texture) {
    for (Entry& e : mEntries) {
        if (e.texture.get() == &texture) {
            e.inUse = false;
            return;
        }
    }
    throw gl::GlError("released a texture the target pool does not own");
}

void TargetPool::endFrame() {
    bool destroyed = false;
    for (Entry& e : mEntries) {
        e.inUse = false;
        if (!e.usedThisFrame) {
            e.texture.reset();
            destroyed = true;
        }
        e.usedThisFrame = false;
    }
    if (destroyed) {
        mEntries.erase(std::remove_if(mEntries.begin(), mEntries.end(),
                                      [](const Entry& e) { return !e.texture; }),
                       mEntries.end());
        // Texture names may be reused by the driver: a cached framebuffer could alias them.
        mFramebuffers.clear();
    }
}

GLuint TargetPool::framebuffer(const std::vector<const gl::Texture*>& colours,
                               const gl::Texture* depth) {
    std::vector<GLuint> key;
    for (const gl::Texture* c : colours) {
        key.push_back(c->name());
    }
    key.push_back(depth ? depth->name() : 0);
    auto it = mFramebuffers.find(key);
    if (it == mFramebuffers.end()) {
        gl::Framebuffer fb(colours, depth);
        it = mFramebuffers.emplace(key, std::move(fb)).first;
    }
    return it->second.name();
}

std::size_t TargetPool::byteSize() const {
    std::size_t bytes = 0;
    for (const Entry& e : mEntries) {
        bytes += e.texture->byteSize();
    }
    return bytes;
}

} // namespace cliphud
