#include "render/printable.h"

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
    std::string out;
    out.reserve(text.size());
    for (char ch : text) {
        unsigned char c = static_cast<unsigned char>(ch);
        if (isControl(c)) {
            appendEscaped(out, c);
        } else {
            out += ch;
        }
    }
    return out;
}

std::string printable(std::string_view text, std::size_t maxBytes) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (out.size() >= maxBytes) {
            out += "...";
            break;
        }
        unsigned char c = static_cast<unsigned char>(text[i]);
        if (isControl(c)) {
            appendEscaped(out, c);
        } else {
            out += char(c);
        }
    }
    return out;
}

} // namespace cliphud
