// The docs tell the truth. In README.md, examples/README.md and docs/*.md, a fenced block with no
// language is output, and every one is checked against what really prints it:
// - after a ```sh block: the block is run with bash from the repository root, and its standard
//   output and error together must be the output block;
// - after `<!-- output of: build/aoplan ARGS -->` (or `<!-- output of (exit N): ... -->`): that
//   command, the same way, which must exit with 0 (or N).
// Anything else that is not output (diagrams, synopses) is fenced as ```text. `build/aoplan` is
// the aoplan under test, and `/tmp/aoplan/`, the scratch folder of the examples, is a folder of
// the test's own. Import timings ("time 0.124 s: reading 0.085 s, ...") are compared without
// their figures. Commands in any ```sh block write only to the scratch folder (or /dev/null):
// never over a tracked file.

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "support/cli_fixture.hpp"
#include "support/products.hpp"

namespace aoplan {
namespace {

namespace fs = std::filesystem;

std::string fmt_place(const fs::path& file, std::size_t line) { return file.filename().string() + ":" + std::to_string(line); }

class Docs : public testing::CliFixture {
protected:
    static fs::path root() { return fs::path(testing::examples_dir()).parent_path(); }

    static std::vector<fs::path> files() {
        std::vector<fs::path> out{root() / "README.md", root() / "examples" / "README.md"};
        for (const auto& e : fs::directory_iterator(root() / "docs"))
            if (e.path().extension() == ".md") out.push_back(e.path());
        return out;
    }

    // The blocks of a Markdown file: the fence's language and the text, with what precedes the
    // fence since the last block.
    struct Block {
        std::string language, text, before;
        std::size_t line = 0;
    };
    static std::vector<Block> blocks(const std::string& text) {
        static const std::regex fence(R"((^|\n)```([A-Za-z0-9_-]*)\n([\s\S]*?)```(?=\n|$))");
        std::vector<Block> out;
        std::size_t last = 0;
        for (std::sregex_iterator it(text.begin(), text.end(), fence), end; it != end; ++it) {
            const auto at = static_cast<std::size_t>(it->position(0));
            Block b{(*it)[2].str(), (*it)[3].str(), text.substr(last, at - last), 0};
            b.line = static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n')) + 2;
            last = at + static_cast<std::size_t>(it->length(0));
            out.push_back(std::move(b));
        }
        return out;
    }

    [[nodiscard]] std::string scratch() const { return (dir_ / "scratch").string() + "/"; }

    [[nodiscard]] std::string in_test(std::string text) const {
        for (auto [from, to] : {std::pair<std::string, std::string>{"build/aoplan", AOPLAN_CLI}, {"/tmp/aoplan/", scratch()}})
            for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) text.replace(at, from.size(), to);
        return text;
    }

    // Runs a script from the repository root: its status, and its standard output and error.
    std::pair<int, std::string> run_script(const std::string& script) {
        fs::create_directories(scratch());
        const fs::path file = dir_ / "script.sh", out = dir_ / "out";
        {
            std::ofstream s(file);
            s << "set -eo pipefail\ncd '" << root().string() << "'\n" << in_test(script);
        }
        const int raw = std::system(("bash '" + file.string() + "' >'" + out.string() + "' 2>&1").c_str());
        return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, testing::slurp(out)};
    }

    static std::string without_timings(const std::string& text) {
        static const std::regex timing(R"(\b[0-9]+\.[0-9]+ s\b)");
        static const std::regex timing_line(R"((^|\n)(  time [^\n]*))");
        std::string out;
        std::size_t last = 0;
        for (std::sregex_iterator it(text.begin(), text.end(), timing_line), end; it != end; ++it) {
            const auto at = static_cast<std::size_t>(it->position(2));
            out += text.substr(last, at - last) + std::regex_replace((*it)[2].str(), timing, "# s");
            last = at + static_cast<std::size_t>(it->length(2));
        }
        return out + text.substr(last);
    }
};

TEST_F(Docs, OutputBlocksAreWhatTheCommandsPrint) {
    static const std::regex marker(R"(<!-- output of(?: \(exit ([0-9]+)\))?: build/aoplan ([^\n]*?) -->\s*$)");
    std::size_t checked = 0;
    for (const fs::path& f : files()) {
        const std::vector<Block> all = blocks(testing::slurp(f));
        for (std::size_t i = 0; i < all.size(); ++i) {
            const Block& b = all[i];
            if (!b.language.empty()) continue;
            SCOPED_TRACE(fmt_place(f, b.line));
            std::smatch m;
            const bool after_sh = i > 0 && all[i - 1].language == "sh" && b.before.find_first_not_of(" \n") == std::string::npos;
            int expected_status = 0;
            std::string script;
            if (after_sh) {
                script = all[i - 1].text;
            } else if (std::regex_search(b.before, m, marker)) {
                expected_status = m[1].matched ? std::stoi(m[1].str()) : 0;
                script = "build/aoplan " + m[2].str() + "\n";
            } else {
                ADD_FAILURE() << "an output block that no command makes: put the command before it (a ```sh block, or "
                                 "<!-- output of: build/aoplan ARGS -->), or fence it as ```text";
                continue;
            }
            const auto [status, out] = run_script(script);
            EXPECT_EQ(status, expected_status) << script << out;
            EXPECT_EQ(without_timings(out), without_timings(in_test(b.text))) << script;
            ++checked;
        }
    }
    EXPECT_GE(checked, 8u);
}

TEST_F(Docs, ExampleCommandsWriteOnlyToTheScratchFolder) {
    // `-o FILE`, `--output FILE`, `--draw FILE`, `--state FILE` written by echo, and shell
    // redirections: each target under /tmp/aoplan/, /dev/null or standard output.
    static const std::regex writes(R"((?:^|\s)(?:-o|--output|--draw)[ =](\S+)|[^0-9&<]>{1,2}\s*([^\s&|;)]+))");
    std::size_t commands = 0;
    for (const fs::path& f : files())
        for (const Block& b : blocks(testing::slurp(f))) {
            if (b.language != "sh") continue;
            static const std::regex comment(R"((^|\s)#[^\n]*)");
            const std::string text = std::regex_replace(b.text, comment, "$1");
            for (std::sregex_iterator it(text.begin(), text.end(), writes), end; it != end; ++it) {
                const std::string target = (*it)[1].matched ? (*it)[1].str() : (*it)[2].str();
                ++commands;
                const bool allowed = target == "-" || target == "/dev/null" || target.rfind("/tmp/aoplan/", 0) == 0;
                EXPECT_TRUE(allowed) << fmt_place(f, b.line) << ": writes " << target << " (use /tmp/aoplan/)";
            }
        }
    EXPECT_GE(commands, 5u);
}

}  // namespace
}  // namespace aoplan
