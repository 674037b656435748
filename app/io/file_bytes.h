#pragma once
// Reading whole input files with a size cap, so a wrong path or a huge file fails fast and
// clearly instead of eating memory; and saying, in our words, why one is not valid JSON.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace cliphud {

// Reads `path` whole; false with `error` ("cannot open: No such file or directory") on failure.
bool readFileBytes(const std::filesystem::path& path, std::size_t maxBytes,
                   std::vector<unsigned char>& bytes, std::string& error);

// Where JSON text came from: a file has lines and columns, a feed line only columns.
enum class JsonText { File, Line };

// Why `text` is not JSON, on one line, with the position of the first problem: "not valid JSON
// at line 3, column 7: expected ',' or '}' after an object member". Columns count bytes from 1.
// For text that the JSON parser refused; the parser's own wording is never passed on.
std::string describeJsonError(std::string_view text, JsonText kind = JsonText::File);

} // namespace cliphud
