#pragma once
// What every fuzz target asserts beyond "no crash": a rejected input gets exactly one line of
// error text (our contract for bad input). A broken contract aborts, so libFuzzer and the
// corpus replay both report it with the input that caused it.

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace cliphud::fuzz {

inline void requireOneLine(std::string_view message) {
    if (message.empty() || message.find('\n') != std::string_view::npos) {
        std::fprintf(stderr, "fuzz: error message is not one line: '%.*s'\n", int(message.size()),
                     message.data());
        std::abort();
    }
}

} // namespace cliphud::fuzz
