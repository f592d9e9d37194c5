#include "suggest.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include <fmt/format.h>

#include "aoplan/model/suggest.hpp"

namespace aoplan::cli {
namespace {

// Every spelling of every option of `app`: "--part", "-o", "--output"...
std::vector<std::string> option_names(const CLI::App& app) {
    std::vector<std::string> out;
    for (const CLI::Option* o : app.get_options()) {
        for (const std::string& n : o->get_lnames()) out.push_back("--" + n);
        for (const std::string& n : o->get_snames()) out.push_back("-" + n);
    }
    return out;
}

// The nearest option names, compared without their dashes: "-l" is not one typo from "-h", and
// "--prat" is as near to "--part" as "prat" to "part".
std::string option_hint(const std::string& spelled, const std::vector<std::string>& names) {
    auto bare = [](const std::string& s) { return s.substr(s.find_first_not_of('-')); };
    std::vector<std::string> bare_names;
    for (const std::string& n : names) bare_names.push_back(bare(n));
    std::vector<std::string> near;
    for (const std::string& b : aoplan::nearest_words(bare(spelled), bare_names))
        for (std::size_t k = 0; k < names.size(); ++k)
            if (bare_names[k] == b && std::find(near.begin(), near.end(), names[k]) == near.end()) near.push_back(names[k]);
    return aoplan::did_you_mean(near);
}

bool knows_option(const CLI::App& app, const std::string& spelled) {
    for (const std::string& n : option_names(app))
        if (n == spelled) return true;
    return false;
}

// "-" is standard input and "-1" a (refused) number: neither is an option.
bool looks_like_option(const std::string& word) {
    if (word.size() < 2 || word[0] != '-') return false;
    const unsigned char c = static_cast<unsigned char>(word[1]);
    return !std::isdigit(c) && c != '.';
}

}  // namespace

std::optional<std::string> unknown_word(const CLI::App& app, int argc, const char* const* argv) {
    const CLI::App* at = &app;
    for (int k = 1; k < argc; ++k) {
        const std::string word = argv[k];
        if (word == "--") break;  // what follows is positional
        if (looks_like_option(word)) {
            // "--part=M" and "-ofile" carry their value.
            const std::string spelled = word[1] == '-' ? word.substr(0, word.find('=')) : word.substr(0, 2);
            if (!knows_option(*at, spelled))
                return fmt::format("unknown option \"{}\"{}", spelled, option_hint(spelled, option_names(*at)));
            continue;
        }
        if (at != &app) continue;  // a positional argument, or an option's value
        std::vector<std::string> names;
        for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; })) {
            if (s->check_name(word)) at = s;
            names.push_back(s->get_name());
        }
        if (at == &app) return fmt::format("unknown command \"{}\"{}", word, aoplan::did_you_mean(word, names));
    }
    return std::nullopt;
}

}  // namespace aoplan::cli
