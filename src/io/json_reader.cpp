#include "io/json_reader.hpp"

#include "aoplan/io/model_loader.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

namespace aoplan {

std::string input_name(const std::string& path) { return path == "-" ? std::string("standard input") : path; }

}  // namespace aoplan

namespace aoplan::io {

namespace {

// Reads in blocks up to a bound, so that an endless input (/dev/zero, a stuck pipe) or a huge
// one fails with a message instead of eating the memory.
std::string read_bounded(std::istream& in, const std::string& name) {
    std::string text;
    std::vector<char> block(1 << 16);
    while (in) {
        in.read(block.data(), static_cast<std::streamsize>(block.size()));
        text.append(block.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > max_input_bytes)
            throw InputError(name, "", fmt::format("larger than {} MiB: not a model, resources, state or matrix file", max_input_bytes >> 20));
    }
    if (in.bad()) throw InputError(name, "", "cannot read the file");
    return text;
}

}  // namespace

std::string read_file(const std::string& path) {
    if (path == "-") return read_bounded(std::cin, input_name(path));
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the file");
    return read_bounded(in, path);
}

std::string line_column(const std::string& text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return fmt::format("line {}, column {}", line, column);
}

std::size_t invalid_utf8(const std::string& text) {
    const auto* b = reinterpret_cast<const unsigned char*>(text.data());
    const std::size_t n = text.size();
    for (std::size_t i = 0; i < n;) {
        const unsigned char c = b[i];
        std::size_t length = 0;
        unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
        if (c < 0x80) length = 1;
        else if (c >= 0xC2 && c <= 0xDF) length = 2;
        else if (c == 0xE0) length = 3, low = 0xA0;
        else if (c >= 0xE1 && c <= 0xEC) length = 3;
        else if (c == 0xED) length = 3, high = 0x9F;  // no surrogates
        else if (c >= 0xEE && c <= 0xEF) length = 3;
        else if (c == 0xF0) length = 4, low = 0x90;
        else if (c >= 0xF1 && c <= 0xF3) length = 4;
        else if (c == 0xF4) length = 4, high = 0x8F;
        else return i;
        if (i + length > n) return i;
        for (std::size_t k = 1; k < length; ++k) {
            const unsigned char lo = k == 1 ? low : 0x80, hi = k == 1 ? high : 0xBF;
            if (b[i + k] < lo || b[i + k] > hi) return i;
        }
        i += length;
    }
    return std::string::npos;
}

std::string escape_pointer_token(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

namespace {

// JSON permits repeated keys and keeps the last; in a model a repeated key is almost always a
// mistake that would silently drop data, so it is refused. nlohmann's parser callback sees
// keys but not their place, so the place is tracked here as a JSON pointer.
class DuplicateKeyFinder {
public:
    bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
        switch (event) {
            case json::parse_event_t::object_start: frames_.push_back({false, 0, {}, {}}); break;
            case json::parse_event_t::array_start: frames_.push_back({true, 0, {}, {}}); break;
            case json::parse_event_t::key: {
                Frame& top = frames_.back();
                top.key = parsed.get<std::string>();
                if (!top.keys.insert(top.key).second && duplicate_.empty()) duplicate_ = pointer();
                break;
            }
            case json::parse_event_t::object_end:
            case json::parse_event_t::array_end:
                frames_.pop_back();
                element_done();
                break;
            case json::parse_event_t::value: element_done(); break;
        }
        return true;
    }
    [[nodiscard]] const std::string& duplicate() const { return duplicate_; }

private:
    struct Frame {
        bool is_array;
        std::size_t index;
        std::string key;
        std::set<std::string> keys;
    };
    void element_done() {
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    }
    std::string pointer() const {
        std::string out;
        for (const Frame& f : frames_) {  // appended piece by piece: g++ 12 -O3 warns (wrongly) about "/" + token
            out += '/';
            out += f.is_array ? std::to_string(f.index) : escape_pointer_token(f.key);
        }
        return out;
    }
    std::vector<Frame> frames_;
    std::string duplicate_;
};

}  // namespace

json parse_json(const std::string& text, const std::string& file) {
    DuplicateKeyFinder finder;
    json doc;
    try {
        doc = json::parse(text, std::ref(finder));
    } catch (const json::parse_error& e) {
        // e.what() carries nlohmann's own prefix; keep only the description after "error: ".
        std::string what = e.what();
        const auto at = what.find("error: ");
        if (at != std::string::npos) what = what.substr(at + 7);
        throw InputError(file, line_column(text, e.byte == 0 ? 0 : e.byte - 1), "JSON syntax error: " + what);
    } catch (const json::out_of_range& e) {
        // A number beyond what a double holds (406): nlohmann gives the literal, not its place.
        std::string what = e.what();
        const auto quote = what.find('\'');
        const std::string literal = quote == std::string::npos ? "" : what.substr(quote + 1, what.find('\'', quote + 1) - quote - 1);
        const std::size_t at = literal.empty() ? std::string::npos : text.find(literal);
        throw InputError(file, at == std::string::npos ? "" : line_column(text, at),
                         fmt::format("the number {} is too large", literal.empty() ? std::string("here") : literal));
    }
    if (!finder.duplicate().empty()) throw InputError(file, finder.duplicate(), "duplicate key");
    return doc;
}

}  // namespace aoplan::io
