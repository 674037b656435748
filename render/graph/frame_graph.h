#pragma once
// A small frame graph in the spirit of Filament's FrameGraph. Each frame the renderer adds
// passes in execution order; each pass's setup declares the targets it creates, reads and
// writes, and returns the function that runs it. compile() culls every pass whose results no
// output pass consumes, and works out when each target is first and last used; execute()
// takes targets from the pool just before their first use and gives them back right after
// their last, so a target exists only while a pass that runs needs it.
//
// No GL is touched before execute(): graphs can be built and compiled in tests without a
// context.

#include "render/graph/texture_desc.h"

#include <functional>
#include <string>
#include <vector>

namespace cliphud {

namespace gl {
class Texture;
}
class TargetPool;
class PassTimer;

using ResourceId = int;

class FrameGraph;

// What a pass's execute function can ask for.
class PassContext {
public:
    GLuint texture(ResourceId id) const;
    const TextureDesc& desc(ResourceId id) const;
    // A framebuffer over targets of this pass (depth may be -1). Imported targets with their own
    // framebuffer (the output) use it directly.
    GLuint framebuffer(const std::vector<ResourceId>& colours, ResourceId depth) const;

private:
    friend class FrameGraph;
    PassContext(FrameGraph& graph, TargetPool& pool) : mGraph(graph), mPool(pool) {}
    FrameGraph& mGraph;
    TargetPool& mPool;
};

using PassExecute = std::function<void(PassContext&)>;

class PassBuilder {
public:
    ResourceId create(const std::string& name, const TextureDesc& desc); // also written
    ResourceId read(ResourceId id);
    ResourceId write(ResourceId id);
    // By value: creating a target may move the graph's storage.
    TextureDesc desc(ResourceId id) const;
    // This pass has an effect outside the graph (presents, reads back, draws the HUD): never cull.
    void markOutput();

private:
    friend class FrameGraph;
    PassBuilder(FrameGraph& graph, int pass) : mGraph(graph), mPass(pass) {}
    FrameGraph& mGraph;
    int mPass;
};

struct PassRecord {
    std::string name;
    std::string reason; // why the frame calls for it
    bool culled = false;
    double milliseconds = -1.0; // -1: not timed
};

struct TargetRecord {
    std::string name;
    TextureDesc desc;
    bool imported = false;
    int firstPass = -1; // -1: never used by a pass that runs
    int lastPass = -1;
};

class FrameGraph {
public:
    // A target that lives outside the graph, such as the output framebuffer's colour.
    ResourceId importTarget(const std::string& name, const TextureDesc& desc, GLuint texture,
                            GLuint framebuffer);

    void addPass(const std::string& name, const std::string& reason,
                 const std::function<PassExecute(PassBuilder&)>& setup);

    // The most recently created target of that name, or -1.
    ResourceId find(const std::string& name) const;

    void compile();
    void execute(TargetPool& pool, PassTimer* timer);

    const std::vector<PassRecord>& passes() const { return mRecords; }
    std::vector<std::string> passesRun() const;
    const std::vector<TargetRecord>& targets() const { return mTargetRecords; }
    // Largest total size of transient targets alive at once, in bytes (after compile()).
    std::size_t peakTransientBytes() const;

private:
    friend class PassBuilder;
    friend class PassContext;

    struct Resource {
        TextureDesc desc;
        std::string name;
        bool imported = false;
        GLuint importedTexture = 0;
        GLuint importedFramebuffer = 0;
        int producer = -1;
        const gl::Texture* texture = nullptr; // while alive during execute
    };
    struct Pass {
        std::vector<ResourceId> reads;
        std::vector<ResourceId> writes;
        bool output = false;
        bool alive = true;
        PassExecute run;
    };

    const Resource& resource(ResourceId id) const;

    std::vector<Resource> mResources;
    std::vector<Pass> mPasses;
    std::vector<PassRecord> mRecords;
    std::vector<TargetRecord> mTargetRecords;
    bool mCompiled = false;
};

} // namespace cliphud
