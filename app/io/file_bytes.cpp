#include "app/io/file_bytes.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace cliphud {

bool readFileBytes(const std::filesystem::path& path, std::size_t maxBytes,
                   std::vector<unsigned char>& bytes, std::string& error) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        error = "is a directory, not a file";
        return false;
    }
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        error = std::string("cannot open: ") + std::strerror(errno);
        return false;
    }
    bytes.clear();
    unsigned char chunk[1 << 16];
    std::size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, f)) > 0) {
        if (bytes.size() + n > maxBytes) {
            std::fclose(f);
            error = "is larger than " + std::to_string(maxBytes >> 20) + " MiB";
            return false;
        }
        bytes.insert(bytes.end(), chunk, chunk + n);
    }
    bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) {
        error = "read error";
        return false;
    }
    return true;
}

} // namespace cliphud

namespace cliphud {
namespace {

using Json = nlohmann::json;

// The first error the parser meets; the SAX interface gives its position for every kind
// (a number too large for a double included), which the exceptions do not.
struct FirstError : nlohmann::json_sax<Json> {
    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(Json::number_integer_t) override { return true; }
    bool number_unsigned(Json::number_unsigned_t) override { return true; }
    bool number_float(Json::number_float_t, const std::string&) override { return true; }
    bool string(std::string&) override { return true; }
    bool binary(Json::binary_t&) override { return true; }
    bool start_object(std::size_t) override { return true; }
    bool key(std::string&) override { return true; }
    bool end_object() override { return true; }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t bytesRead, const std::string&,
                     const nlohmann::detail::exception& e) override {
        found = true;
        position = bytesRead;
        id = e.id;
        what = e.what();
        return false;
    }

    bool found = false;
    std::size_t position = 0; // bytes read when the parser stopped, the offending one included
    int id = 0;
    std::string what;
};

// The parser's structured message, "... syntax error while parsing CONTEXT - PROBLEM[; last
// read: '...'][; expected ...]", taken apart; its words are only matched, never shown.
struct ParserMessage {
    std::string context;
    std::string problem;
    bool endExpected = false; // the JSON value was complete and text followed it
};

ParserMessage splitMessage(const std::string& what) {
    ParserMessage m;
    const std::string syntax = "syntax error while parsing ";
    std::size_t at = what.find(syntax);
    std::size_t dash = at == std::string::npos ? at : what.find(" - ", at);
    if (dash == std::string::npos) {
        return m;
    }
    at += syntax.size();
    m.context = what.substr(at, dash - at);
    std::string rest = what.substr(dash + 3);
    std::size_t lastRead = rest.find("; last read: ");
    m.problem = rest.substr(0, lastRead != std::string::npos ? lastRead : rest.find("; expected "));
    const std::string end = "; expected end of input";
    m.endExpected =
        rest.size() >= end.size() && rest.compare(rest.size() - end.size(), end.size(), end) == 0;
    return m;
}

// A token kind as the parser names it, in the words of our messages.
std::string tokenWords(const std::string& token) {
    static const std::pair<const char*, const char*> kNames[] = {
        {"string literal", "a string"}, {"number literal", "a number"}, {"true literal", "true"},
        {"false literal", "false"},     {"null literal", "null"},       {"end of input", "the end"},
    };
    for (const auto& [parser, ours] : kNames) {
        if (token == parser) {
            return ours;
        }
    }
    return token; // punctuation, already quoted: '}'
}

// One byte of the file as a message shows it: 'x', or its hex value when it would not print.
std::string byteWords(unsigned char c) {
    if (c > 0x20 && c < 0x7f) {
        return std::string("'") + char(c) + "'";
    }
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "byte 0x%02X", c);
    return buffer;
}

bool isWordByte(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0;
}

bool isNumberByte(char c) {
    return std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '+' || c == '.' ||
           c == 'e' || c == 'E';
}

// Where the token ending at `last` starts: the parser stops on a token's last byte, but the
// user looks for its first.
std::size_t tokenStart(std::string_view text, std::size_t last) {
    if (last >= text.size()) {
        return last;
    }
    std::size_t at = last;
    if (text[last] == '"') {
        while (at > 0 && !(text[at - 1] == '"' && (at < 2 || text[at - 2] != '\\'))) {
            --at;
        }
        return at > 0 ? at - 1 : last;
    }
    while (at > 0 && (isNumberByte(text[at - 1]) || isWordByte(text[at - 1])) &&
           (isNumberByte(text[last]) || isWordByte(text[last]))) {
        --at;
    }
    return at;
}

std::string positionWords(std::string_view text, std::size_t at, JsonText kind) {
    std::size_t lineStart = 0;
    std::size_t line = 1;
    for (std::size_t i = 0; i < at && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            lineStart = i + 1;
        }
    }
    std::string column = "column " + std::to_string(at - lineStart + 1);
    return kind == JsonText::Line ? column : "line " + std::to_string(line) + ", " + column;
}

} // namespace

std::string describeJsonError(std::string_view text, JsonText kind) {
    const std::string unit = kind == JsonText::File ? "file" : "line";
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        return "not valid JSON: the " + unit + (text.empty() ? " is empty" : " holds only spaces");
    }
    FirstError error;
    Json::sax_parse(text.begin(), text.end(), &error);
    if (!error.found) {
        return "not valid JSON";
    }
    // The byte the parser stopped on, or the end when it ran out of text.
    std::size_t last = std::min(error.position, text.size() + 1) - (error.position > 0 ? 1 : 0);
    std::size_t at = last;
    std::string problem;
    ParserMessage m = splitMessage(error.what);
    // The parser may stop past the last byte (a UTF-8 sequence or a word cut off by the end).
    auto byteAt = [&](std::size_t i) {
        return i < text.size() ? byteWords(static_cast<unsigned char>(text[i]))
                               : "the end of the " + unit;
    };
    // What belongs where the parser stopped, from where in the JSON it was.
    std::string expected = m.context == "object"  ? "expected ',' or '}' after an object member"
                           : m.context == "array" ? "expected ',' or ']' after an array element"
                           : m.context == "object key" ? "expected a member name in double quotes"
                           : m.context == "object separator"
                               ? "expected ':' after a member name"
                               : "expected a value (an object, array, string, number, "
                                 "true, false or null)";
    if (error.id == 406) {
        at = tokenStart(text, last);
        problem = "the number " +
                  std::string(text.substr(at, std::min<std::size_t>(last + 1 - at, 40))) +
                  " is too large (beyond 1.8e308)";
    } else if (m.problem == "unexpected end of input" ||
               m.problem == "invalid string: missing closing quote") {
        at = text.size();
        problem = "the " + unit + " ends before the JSON is complete" +
                  (m.problem.find("quote") != std::string::npos ? ", inside a string" : "");
    } else if (m.endExpected) {
        at = tokenStart(text, last);
        problem = "more text after the end of the JSON value";
    } else if (m.problem.rfind("unexpected ", 0) == 0) {
        at = tokenStart(text, last);
        std::string found = tokenWords(m.problem.substr(11));
        problem = expected + ", found " + found;
        if ((m.context == "object key" && found == "'}'") ||
            (m.context == "value" && found == "']'")) {
            problem += " (JSON allows no ',' before " + found + ")";
        }
    } else if (m.problem == "invalid literal") {
        std::size_t begin = last;
        while (begin > 0 && isWordByte(text[begin - 1])) {
            --begin;
        }
        std::size_t end = last;
        while (end < text.size() && isWordByte(text[end])) {
            ++end;
        }
        if (end > begin) {
            at = begin;
            problem = expected + ", found the word '" +
                      std::string(text.substr(begin, std::min<std::size_t>(end - begin, 24))) + "'";
        } else {
            problem = expected + ", found " + byteAt(last);
        }
    } else if (m.problem.rfind("invalid number", 0) == 0) {
        std::size_t begin = last;
        while (begin > 0 && isNumberByte(text[begin - 1])) {
            --begin;
        }
        at = begin;
        std::size_t end = last < text.size() && isNumberByte(text[last]) ? last + 1 : last;
        problem = "malformed number '" +
                  std::string(text.substr(begin, std::min<std::size_t>(end - begin, 40))) + "'";
    } else if (m.problem.rfind("invalid string: control character", 0) == 0) {
        char buffer[96];
        unsigned c = last < text.size() ? static_cast<unsigned char>(text[last]) : 0;
        std::snprintf(buffer, sizeof buffer,
                      "a string holds control byte 0x%02X as is; write it escaped, as \\u%04X", c,
                      c);
        problem = buffer;
    } else if (m.problem == "invalid string: ill-formed UTF-8 byte") {
        problem = last < text.size()
                      ? "a string holds " + byteAt(last) + ", which is not UTF-8 there"
                      : "the " + unit + " ends inside a UTF-8 sequence";
    } else if (m.problem == "invalid string: forbidden character after backslash") {
        problem = "a string has an unknown escape; after '\\' come \", \\, /, b, f, n, r, t or u";
    } else if (m.problem.rfind("invalid string:", 0) == 0) {
        problem = "a string has a malformed \\u escape (4 hex digits; surrogates in pairs)";
    } else if (m.problem.rfind("invalid BOM", 0) == 0) {
        at = 0;
        problem = "the " + unit + " starts with a broken UTF-8 byte order mark";
    } else {
        problem = "the JSON is malformed here";
    }
    return "not valid JSON at " + positionWords(text, at, kind) + ": " + problem;
}

} // namespace cliphud
