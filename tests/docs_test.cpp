// The docs tell the truth: every command block marked `<!-- output of: build/aoplan ARGS -->` in
// README.md and docs/*.md is run, and its output must be the fenced block that follows, byte
// for byte.

#include <cstdlib>
#include <filesystem>
#include <regex>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "support/cli_fixture.hpp"
#include "support/products.hpp"

namespace aoplan {
namespace {

namespace fs = std::filesystem;

class Docs : public testing::CliFixture {};

TEST_F(Docs, MarkedOutputBlocksAreWhatTheCommandsPrint) {
    const fs::path root = fs::path(testing::examples_dir()).parent_path();
    std::vector<fs::path> files{root / "README.md"};
    for (const auto& e : fs::directory_iterator(root / "docs"))
        if (e.path().extension() == ".md") files.push_back(e.path());
    const std::regex marked(R"(<!-- output of: build/aoplan ([^\n]*?) -->\n```\n([\s\S]*?)```\n)");
    std::size_t checked = 0;
    for (const fs::path& f : files) {
        const std::string text = testing::slurp(f);
        for (std::sregex_iterator it(text.begin(), text.end(), marked), end; it != end; ++it) {
            SCOPED_TRACE(f.filename().string() + ": build/aoplan " + (*it)[1].str());
            // Commands name files relative to the repository root.
            const fs::path out = dir_ / "out";
            const std::string command = "cd '" + root.string() + "' && '" + std::string(AOPLAN_CLI) + "' " +
                                        (*it)[1].str() + " >'" + out.string() + "'";
            const int raw = std::system(command.c_str());
            EXPECT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << command;
            EXPECT_EQ(testing::slurp(out), (*it)[2].str());
            ++checked;
        }
    }
    EXPECT_GE(checked, 2u);
}

}  // namespace
}  // namespace aoplan
