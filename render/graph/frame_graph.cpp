#include "render/graph/frame_graph.h"

#include "render/gl/gl_error.h"
#include "render/graph/pass_timer.h"
#include "render/graph/target_pool.h"

#include <algorithm>

namespace cliphud {

ResourceId PassBuilder::create(const std::string& name, const TextureDesc& desc) {
    FrameGraph::Resource r;
    r.desc = desc;
    r.name = name;
    r.producer = mPass;
    mGraph.mResources.push_back(r);
    ResourceId id = ResourceId(mGraph.mResources.size()) - 1;
    mGraph.mPasses[std::size_t(mPass)].writes.push_back(id);
    return id;
}

ResourceId PassBuilder::read(ResourceId id) {
    mGraph.resource(id);
    mGraph.mPasses[std::size_t(mPass)].reads.push_back(id);
    return id;
}

ResourceId PassBuilder::write(ResourceId id) {
    mGraph.resource(id);
    mGraph.mPasses[std::size_t(mPass)].writes.push_back(id);
    return id;
}

TextureDesc PassBuilder::desc(ResourceId id) const {
    return mGraph.resource(id).desc;
}

void PassBuilder::markOutput() {
    mGraph.mPasses[std::size_t(mPass)].output = true;
}

const FrameGraph::Resource& FrameGraph::resource(ResourceId id) const {
    if (id < 0 || std::size_t(id) >= mResources.size()) {
        throw gl::GlError("frame graph: no resource " + std::to_string(id));
    }
    return mResources[std::size_t(id)];
}

ResourceId FrameGraph::importTarget(const std::string& name, const TextureDesc& desc,
                                    GLuint texture, GLuint framebuffer) {
    Resource r;
    r.desc = desc;
    r.name = name;
    r.imported = true;
    r.importedTexture = texture;
    r.importedFramebuffer = framebuffer;
    mResources.push_back(r);
    return ResourceId(mResources.size()) - 1;
}

void FrameGraph::addPass(const std::string& name, const std::string& reason,
                         const std::function<PassExecute(PassBuilder&)>& setup) {
    mPasses.emplace_back();
    mRecords.push_back({name, reason, false, -1.0});
    PassBuilder builder(*this, int(mPasses.size()) - 1);
    mPasses.back().run = setup(builder);
    mCompiled = false;
}

ResourceId FrameGraph::find(const std::string& name) const {
    for (std::size_t i = mResources.size(); i-- > 0;) {
        if (!mResources[i].imported && mResources[i].name == name) {
            return ResourceId(i);
        }
    }
    return -1;
}

void FrameGraph::compile() {
    // Walk backwards: a pass lives if it is an output or writes something a living pass reads.
    std::vector<char> needed(mResources.size(), 0);
    for (std::size_t i = mPasses.size(); i-- > 0;) {
        Pass& p = mPasses[i];
        bool feeds = std::any_of(p.writes.begin(), p.writes.end(),
                                 [&](ResourceId w) { return needed[std::size_t(w)] != 0; });
        p.alive = p.output || feeds;
        mRecords[i].culled = !p.alive;
        if (p.alive) {
            for (ResourceId r : p.reads) {
                needed[std::size_t(r)] = 1;
            }
        }
    }
    mTargetRecords.clear();
    for (const Resource& r : mResources) {
        mTargetRecords.push_back({r.name, r.desc, r.imported, -1, -1});
    }
    for (std::size_t i = 0; i < mPasses.size(); ++i) {
        if (!mPasses[i].alive) {
            continue;
        }
        auto touch = [&](ResourceId id) {
            TargetRecord& t = mTargetRecords[std::size_t(id)];
            if (t.firstPass < 0) {
                t.firstPass = int(i);
            }
            t.lastPass = int(i);
        };
        std::for_each(mPasses[i].reads.begin(), mPasses[i].reads.end(), touch);
        std::for_each(mPasses[i].writes.begin(), mPasses[i].writes.end(), touch);
    }
    mCompiled = true;
}

std::size_t FrameGraph::peakTransientBytes() const {
    std::size_t peak = 0;
    for (std::size_t i = 0; i < mPasses.size(); ++i) {
        std::size_t alive = 0;
        for (const TargetRecord& t : mTargetRecords) {
            if (!t.imported && t.firstPass >= 0 && t.firstPass <= int(i) && t.lastPass >= int(i)) {
                alive += t.desc.byteSize();
            }
        }
        peak = std::max(peak, alive);
    }
    return peak;
}

std::vector<std::string> FrameGraph::passesRun() const {
    std::vector<std::string> names;
    for (const PassRecord& r : mRecords) {
        if (!r.culled) {
            names.push_back(r.name);
        }
    }
    return names;
}

void FrameGraph::execute(TargetPool& pool, PassTimer* timer) {
    if (!mCompiled) {
        compile();
    }
    PassContext context(*this, pool);
    for (std::size_t i = 0; i < mPasses.size(); ++i) {
        Pass& p = mPasses[i];
        if (!p.alive) {
            continue;
        }
        for (std::size_t r = 0; r < mResources.size(); ++r) {
            Resource& res = mResources[r];
            if (!res.imported && mTargetRecords[r].firstPass == int(i)) {
                res.texture = &pool.acquire(res.desc);
            }
        }
        if (timer) {
            timer->begin(mRecords[i].name);
        }
        p.run(context);
        if (timer) {
            timer->end();
        }
        for (std::size_t r = 0; r < mResources.size(); ++r) {
            Resource& res = mResources[r];
            if (!res.imported && mTargetRecords[r].lastPass == int(i) && res.texture) {
                pool.release(*res.texture);
                res.texture = nullptr;
            }
        }
    }
    if (timer) {
        std::vector<double> ms = timer->collect();
        std::size_t k = 0;
        for (PassRecord& r : mRecords) {
            if (!r.culled && k < ms.size()) {
                r.milliseconds = ms[k++];
            }
        }
    }
}

GLuint PassContext::texture(ResourceId id) const {
    const FrameGraph::Resource& r = mGraph.resource(id);
    if (r.imported) {
        return r.importedTexture;
    }
    if (r.texture == nullptr) {
        throw gl::GlError("frame graph: target '" + r.name + "' used outside its lifetime");
    }
    return r.texture->name();
}

const TextureDesc& PassContext::desc(ResourceId id) const {
    return mGraph.resource(id).desc;
}

GLuint PassContext::framebuffer(const std::vector<ResourceId>& colours, ResourceId depth) const {
    if (colours.size() == 1 && depth < 0 && mGraph.resource(colours[0]).imported) {
        return mGraph.resource(colours[0]).importedFramebuffer;
    }
    std::vector<const gl::Texture*> c;
    for (ResourceId id : colours) {
        const FrameGraph::Resource& r = mGraph.resource(id);
        if (r.imported || r.texture == nullptr) {
            throw gl::GlError("frame graph: cannot attach '" + r.name + "' here");
        }
        c.push_back(r.texture);
    }
    const gl::Texture* d = nullptr;
    if (depth >= 0) {
        d = mGraph.resource(depth).texture;
        if (d == nullptr) {
            throw gl::GlError("frame graph: depth target used outside its lifetime");
        }
    }
    return mPool.framebuffer(c, d);
}

} // namespace cliphud
