#include "app/cli/environment_choice.h"

#include "app/io/hdr_file.h"

namespace cliphud {

std::vector<OptionSpec> withEnvironmentOption(std::vector<OptionSpec> options) {
    options.push_back({"env", "FILE.hdr",
                       "light the scene with this equirectangular Radiance .hdr image (2:1, up "
                       "to 8192x4096); sets env.source=file"});
    return options;
}

std::shared_ptr<const FloatImage> applyEnvironmentOption(const CommandLine& cl,
                                                         Settings& settings) {
    if (!cl.has("env")) {
        return nullptr;
    }
    auto image = std::make_shared<const FloatImage>(loadHdrFile(cl.value("env")));
    settings.change([](Options& o) { o.env.source = EnvironmentSource::File; });
    return image;
}

} // namespace cliphud
