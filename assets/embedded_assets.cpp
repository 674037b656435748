#include "assets/embedded_assets.h"

namespace cliphud {

const EmbeddedAsset* findEmbeddedAsset(std::string_view path) {
    for (const EmbeddedAsset* a = embeddedAssetsBegin(); a != embeddedAssetsEnd(); ++a) {
        if (path == a->path) {
            return a;
        }
    }
    return nullptr;
}

} // namespace cliphud
