#include "app/bench/ibl_bench.h"

#include "app/bench/median.h"
#include "app/platform/egl_context.h"
#include "render/environment/environment_prefilter.h"
#include "render/gl/program.h"
#include "render/graph/pass_timer.h"
#include "shaders/environment_interface.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace cliphud {
namespace {

constexpr float kPi = 3.14159265358979f;

double luminance(const float* rgba) {
    return 0.2126 * rgba[0] + 0.7152 * rgba[1] + 0.0722 * rgba[2];
}

struct ErrorMeasure {
    double logRmse = 0.0;
    double maxRel = 0.0;
};

// Row `row` of two result images (width values of 4 floats) against each other.
ErrorMeasure compareRow(const std::vector<float>& candidate, const std::vector<float>& reference,
                        int width, int row) {
    const float* c = candidate.data() + std::size_t(row) * std::size_t(width) * 4;
    const float* r = reference.data() + std::size_t(row) * std::size_t(width) * 4;
    double mean = 0.0;
    for (int i = 0; i < width; ++i) {
        mean += luminance(r + 4 * i);
    }
    const double e = std::max(1e-3 * mean / width, 1e-6);
    ErrorMeasure m;
    double sum = 0.0;
    for (int i = 0; i < width; ++i) {
        const double yc = std::max(luminance(c + 4 * i), 0.0);
        const double yr = std::max(luminance(r + 4 * i), 0.0);
        const double d = std::log((yc + e) / (yr + e));
        sum += d * d;
        m.maxRel = std::max(m.maxRel, std::abs(yc - yr) / (yr + e));
    }
    m.logRmse = std::sqrt(sum / width);
    return m;
}

} // namespace

std::string IblBenchConfig::name() const {
    return environment + ": " + std::to_string(knobs.specularSamples) + " samples, face " +
           std::to_string(knobs.faceSize) + ", " + std::to_string(knobs.mipCount) + " mips, " +
           (knobs.irradiance == IrradianceMethod::Sh ? "sh" : "map");
}

std::vector<IblBenchConfig> iblBenchGrid() {
    std::vector<IblBenchConfig> grid;
    for (const char* env : {"sun", "sky"}) {
        auto add = [&](int samples, int face, int mips, IrradianceMethod irradiance) {
            IblBenchConfig c;
            c.environment = env;
            c.knobs.specularSamples = samples;
            c.knobs.faceSize = face;
            c.knobs.mipCount = mips;
            c.knobs.irradiance = irradiance;
            grid.push_back(c);
        };
        for (int samples : {8, 16, 32, 64, 128, 256, 512}) {
            add(samples, 128, 6, IrradianceMethod::Sh);
        }
        add(64, 64, 6, IrradianceMethod::Sh);
        add(64, 256, 6, IrradianceMethod::Sh);
        add(256, 256, 6, IrradianceMethod::Sh);
        add(32, 64, 6, IrradianceMethod::Sh);
        for (int mips : {4, 5, 8}) {
            add(64, 128, mips, IrradianceMethod::Sh);
        }
        add(64, 128, 6, IrradianceMethod::Map);
        add(256, 128, 6, IrradianceMethod::Map);
    }
    return grid;
}

FloatImage iblBenchSunImage(int width) {
    FloatImage image;
    image.name = "generated sun and window";
    image.width = width;
    image.height = width / 2;
    image.rgb.resize(std::size_t(image.width) * std::size_t(image.height) * 3);
    const glm::vec3 sun = glm::normalize(glm::vec3(0.5f, 0.55f, -0.65f));
    const float sunCos = std::cos(1.5f * kPi / 180.0f);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            // The inverse of equirectUv (ibl_common.glsl): u from -Z turning toward +X.
            const float phi = ((float(x) + 0.5f) / float(image.width) - 0.5f) * 2.0f * kPi;
            const float theta = (float(y) + 0.5f) / float(image.height) * kPi;
            const glm::vec3 d(std::sin(theta) * std::sin(phi), std::cos(theta),
                              -std::sin(theta) * std::cos(phi));
            const float elevation = 90.0f - theta * 180.0f / kPi;
            const float longitude = phi * 180.0f / kPi;
            glm::vec3 c = d.y > 0.0f ? glm::mix(glm::vec3(1.1f, 1.2f, 1.3f),
                                                glm::vec3(0.25f, 0.4f, 0.9f), d.y)
                                     : glm::vec3(0.12f, 0.1f, 0.08f);
            if (longitude > 60.0f && longitude < 120.0f && elevation > 5.0f && elevation < 35.0f) {
                const int cell = int((longitude - 60.0f) / 6.0f) + int((elevation - 5.0f) / 6.0f);
                c = cell % 2 ? glm::vec3(40.0f) : glm::vec3(0.05f);
            }
            if (glm::dot(d, sun) > sunCos) {
                c = glm::vec3(4000.0f, 3800.0f, 3400.0f);
            }
            float* p = image.at(x, y);
            p[0] = c.r;
            p[1] = c.g;
            p[2] = c.b;
        }
    }
    return image;
}

struct IblBench::State {
    struct Reference {
        gl::CubeTexture source; // kept: every row's error is against the same mip 0
        std::vector<float> values;
        double noise = 0.0;
        double ms = 0.0;
    };

    explicit State(const IblBenchSetup& s)
        : context(64, 64, false), setup(s), timer(chooseTimerClock()),
          reference(gl::Program::compute("ibl_reference.comp", "#define REFERENCE 1\n")),
          lookup(gl::Program::compute("ibl_reference.comp")) {}

    int width() const { return 6 * setup.evalSize * setup.evalSize; }
    int rows() const { return setup.roughnessLevels + 1; }

    EnvironmentRequest request(const std::string& environment, const PrefilterKnobs& knobs) {
        EnvironmentRequest r;
        r.knobs = knobs;
        if (environment == "sky") {
            const Scene scene;
            r.source = EnvironmentSource::Sky;
            r.skyZenith = scene.skyZenith;
            r.skyHorizon = scene.skyHorizon;
        } else {
            if (!sunImage) {
                sunImage = std::make_shared<FloatImage>(iblBenchSunImage(1024));
            }
            r.source = EnvironmentSource::File;
            r.file = sunImage;
        }
        return r;
    }

    std::vector<float> dispatch(const gl::Program& program, const PrefilteredEnvironment* env,
                                GLuint source, int samples, unsigned seed) {
        gl::Texture out(GL_RGBA32F, width(), rows());
        program.use();
        program.set("uEvalSize", setup.evalSize);
        program.set("uRoughnessCount", setup.roughnessLevels);
        program.set("uSamples", samples);
        glUniform1ui(glGetUniformLocation(program.name(), "uSeed"), seed);
        glBindTextureUnit(0, source);
        if (env) {
            program.set("uMipCount", float(env->radiance.levels()));
            program.set("uIrradiance", env->irradianceMap ? ENV_IRRADIANCE_MAP : ENV_IRRADIANCE_SH);
            glBindTextureUnit(1, env->radiance.name());
            glBindTextureUnit(2, env->irradianceMap.name());
            glBindTextureUnit(3, env->irradianceSh.name());
        }
        glBindImageTexture(0, out.name(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        glDispatchCompute(GLuint((width() + 63) / 64), GLuint(rows()), 1);
        glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
        std::vector<float> values(std::size_t(width()) * std::size_t(rows()) * 4);
        glGetTextureImage(out.name(), 0, GL_RGBA, GL_FLOAT, GLsizei(values.size() * sizeof(float)),
                          values.data());
        for (GLuint unit = 0; unit < 4; ++unit) {
            glBindTextureUnit(unit, 0);
        }
        glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        glUseProgram(0);
        return values;
    }

    Reference& referenceFor(const std::string& environment) {
        auto found = references.find(environment);
        if (found != references.end()) {
            return found->second;
        }
        // The unfiltered source at the largest face the sweep uses (the sky's follows the
        // face size; an image's follows its width).
        PrefilterKnobs knobs;
        knobs.faceSize = 256;
        knobs.mipCount = 1;
        knobs.specularSamples = 1;
        Reference ref;
        ref.source = prefilter.prefilter(request(environment, knobs)).source;
        const int half = std::max(1, setup.referenceSamples / 2);
        timer.begin("reference");
        std::vector<float> a = dispatch(reference, nullptr, ref.source.name(), half, 1u);
        std::vector<float> b = dispatch(reference, nullptr, ref.source.name(), half, 2u);
        timer.end();
        ref.ms = timer.collect().at(0);
        ref.values.resize(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            ref.values[i] = 0.5f * (a[i] + b[i]);
        }
        double sum = 0.0;
        for (int row = 0; row < setup.roughnessLevels; ++row) {
            const double e = compareRow(a, b, width(), row).logRmse;
            sum += e * e;
        }
        // The mean's error is half the difference of two independent halves' (in RMS terms).
        ref.noise = 0.5 * std::sqrt(sum / setup.roughnessLevels);
        return references.emplace(environment, std::move(ref)).first->second;
    }

    EglContext context;
    IblBenchSetup setup;
    PassTimer timer;
    EnvironmentPrefilter prefilter;
    gl::Program reference;
    gl::Program lookup;
    std::shared_ptr<const FloatImage> sunImage;
    std::map<std::string, Reference> references;
};

IblBench::IblBench(const IblBenchSetup& setup)
    : mSetup(setup), mState(std::make_unique<State>(setup)) {
    mClock = timerClockName(mState->timer.clock());
}

IblBench::~IblBench() = default;

std::string IblBench::device() const {
    return mState->context.description();
}

double IblBench::referenceNoise(const std::string& environment) const {
    auto found = mState->references.find(environment);
    return found == mState->references.end() ? 0.0 : found->second.noise;
}

double IblBench::referenceMs(const std::string& environment) const {
    auto found = mState->references.find(environment);
    return found == mState->references.end() ? 0.0 : found->second.ms;
}

IblBenchRow IblBench::run(const IblBenchConfig& config) {
    State& st = *mState;
    const State::Reference& ref = st.referenceFor(config.environment);
    const EnvironmentRequest request = st.request(config.environment, config.knobs);
    IblBenchRow row;
    row.config = config;
    std::vector<double> ms;
    PrefilteredEnvironment env;
    for (int run = 0; run <= mSetup.runs; ++run) {
        env = PrefilteredEnvironment();
        glFinish();
        st.timer.begin("prefilter");
        env = st.prefilter.prefilter(request);
        st.timer.end();
        const double t = st.timer.collect().at(0);
        if (run > 0) { // the first one compiles and warms the driver's caches
            ms.push_back(t);
        }
    }
    row.medianMs = median(ms);
    row.bytes = env.byteSize();
    const std::vector<float> values = st.dispatch(st.lookup, &env, 0, 0, 0u);
    double sum = 0.0;
    for (int level = 0; level < mSetup.roughnessLevels; ++level) {
        const ErrorMeasure m = compareRow(values, ref.values, st.width(), level);
        row.specularLogRmse.push_back(m.logRmse);
        row.specularMaxRel = std::max(row.specularMaxRel, m.maxRel);
        sum += m.logRmse * m.logRmse;
    }
    row.specularLogRmseAll = std::sqrt(sum / mSetup.roughnessLevels);
    const ErrorMeasure irradiance =
        compareRow(values, ref.values, st.width(), mSetup.roughnessLevels);
    row.irradianceLogRmse = irradiance.logRmse;
    row.irradianceMaxRel = irradiance.maxRel;
    return row;
}

} // namespace cliphud
