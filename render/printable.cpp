#include "render/printable.h"

#include <algorithm>

namespace cliphud {
namespace {

bool isControl(unsigned char c) {
    return c < 0x20 || c == 0x7f;
}

void appendEscaped(std::string& out, unsigned char c) {
    static const char kHex[] = "0123456789abcdef";
    out += "\\x";
    out += kHex[c >> 4];
    out += kHex[c & 15];
}

} // namespace

std::string escapeControlBytes(std::string_view text) {
    return printable(text, std::string::npos);
}

std::string printable(std::string_view text, std::size_t maxBytes) {
    std::string out;
    out.reserve(std::min(text.size(), maxBytes));
    for (char ch : text) {
        if (out.size() >= maxBytes) {
            out += "...";
            break;
        }
        unsigned char c = static_cast<unsigned char>(ch);
        if (isControl(c)) {
            appendEscaped(out, c);
        } else {
            out += ch;
        }
    }
    return out;
}

} // namespace cliphud
