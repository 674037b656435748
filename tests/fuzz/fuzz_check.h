#pragma once
// What every fuzz target asserts beyond "no crash": a rejected input gets exactly one line of
// error text with no control bytes (our contract for bad input: a name from the file
// cannot split or garble the line). A broken contract aborts, so libFuzzer and the
// corpus replay both report it with the input that caused it.

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace cliphud::fuzz {

inline void requireOneLine(std::string_view message) {
    bool control = false;
    for (char c : message) {
        control = control || static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    }
    if (message.empty() || control) {
        std::fprintf(stderr, "fuzz: error message is not one line: '%.*s'\n", int(message.size()),
                     message.data());
        std::abort();
    }
}

} // namespace cliphud::fuzz
