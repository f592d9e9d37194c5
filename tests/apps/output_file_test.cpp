// Files the command line writes (apps/output_file.cpp): a failed write is an error (exit 2)
// that leaves the user's file as it was and no temporary file behind; an input is never
// overwritten; links and permissions are kept; a list stops once its reader is gone.

#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/cli_fixture.hpp"
#include "support/products.hpp"

namespace {

namespace fs = std::filesystem;
using aoplan::testing::Outcome;
using aoplan::testing::slurp;
using namespace std::chrono_literals;

class OutputFile : public aoplan::testing::CliFixture {
protected:
    // The names in a folder, to see that no temporary file is left.
    static std::vector<std::string> names_in(const fs::path& dir) {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
};

// A 64 KiB file system of its own (tmpfs), when the tests run as root; unmounted at the end.
class SmallDisk {
public:
    explicit SmallDisk(const fs::path& at) : at_(at) {
        fs::create_directories(at_);
        mounted_ = ::geteuid() == 0 && ::mount("tmpfs", at_.c_str(), "tmpfs", 0, "size=64k") == 0;
    }
    ~SmallDisk() {
        if (mounted_) ::umount(at_.c_str());
    }
    SmallDisk(const SmallDisk&) = delete;
    SmallDisk& operator=(const SmallDisk&) = delete;
    [[nodiscard]] bool mounted() const { return mounted_; }

private:
    fs::path at_;
    bool mounted_ = false;
};

TEST_F(OutputFile, AFullDiskLeavesTheOldFileAndNothingElse) {
    SmallDisk disk(path("disk"));
    if (!disk.mounted()) GTEST_SKIP() << "needs root to mount a small tmpfs";
    // The graph of a 12-part complete product in JSON is megabytes: far beyond 64 KiB.
    const std::string model = write("complete12.json", aoplan::testing::complete_product(12));
    const std::string old_file = write("disk/graph.json", "the old graph\n");
    // The rest of the disk taken, for the outputs that are small.
    ASSERT_NE(std::system(("dd if=/dev/zero of=" + path("disk/filler") + " bs=4k count=100 2>/dev/null").c_str()), 0);
    struct Case {
        std::string args;
        std::string target;
    };
    const std::vector<Case> cases = {
        {"graph " + model + " --format json -o " + old_file, old_file},
        {"graph " + model + " --format dot --force -o " + old_file, old_file},
        {"graph " + model + " --format json -o " + path("disk/new.json"), path("disk/new.json")},
        {"replace " + model + " --part p0 --limit 1 --draw " + path("disk/new.dot"), path("disk/new.dot")},
        {"import-matrices --liaisons " + write("liaisons.csv", "0,1\n1,0\n") + " --convention blocked -o " + old_file, old_file},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        const Outcome r = run(c.args);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find(c.target + ": the file could not be written (No space left on device)"), std::string::npos) << r.err;
        EXPECT_EQ(slurp(old_file), "the old graph\n");
        EXPECT_EQ(names_in(path("disk")), (std::vector<std::string>{"filler", "graph.json"}));
    }
}

TEST_F(OutputFile, DevicesAreWrittenDirectlyAndTheirErrorsAreErrors) {
    if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
    const std::string model = example("satellite.json");
    for (const std::string& args : {"graph " + model + " -o /dev/full", "graph " + model + " --format json -o /dev/full"}) {
        SCOPED_TRACE(args);
        const Outcome r = run(args);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("/dev/full: the file could not be written (No space left on device)"), std::string::npos) << r.err;
    }
    // An SVG is written by Graphviz's dot, whose failure is reported as such.
    for (const std::string& args : {"graph " + model + " --format svg -o /dev/full", "replace " + model + " --part M --limit 1 --draw /dev/full"}) {
        SCOPED_TRACE(args);
        const Outcome r = run(args);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("error: /dev/full: Graphviz's dot could not draw or write the drawing"), std::string::npos) << r.err;
    }
    // /dev/null is still a device after the write: a rename would have replaced it.
    const Outcome r = run("graph " + model + " -o /dev/null");
    EXPECT_EQ(r.status, 0) << r.err;
    struct stat s {};
    ASSERT_EQ(::stat("/dev/null", &s), 0);
    EXPECT_TRUE(S_ISCHR(s.st_mode));
}

TEST_F(OutputFile, AnInputIsNeverOverwritten) {
    const std::string text = slurp(example("satellite.json"));
    const std::string model = write("satellite.json", text);
    const std::string liaisons = write("liaisons.csv", "0,1\n1,0\n");
    fs::create_symlink(model, path("link.json"));
    for (const std::string& args :
         {"graph " + model + " -o " + model, "graph " + model + " --format json -o " + path("link.json"),
          "replace " + model + " --part M --draw " + model,
          "import-matrices --liaisons " + liaisons + " --convention blocked -o " + liaisons}) {
        SCOPED_TRACE(args);
        const Outcome r = run(args);
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("it is also an input of the command"), std::string::npos) << r.err;
        EXPECT_EQ(r.out, "");  // refused before any plan is listed
    }
    EXPECT_EQ(slurp(model), text);
    EXPECT_EQ(slurp(liaisons), "0,1\n1,0\n");
}

TEST_F(OutputFile, ReplacingAFileKeepsItsLinkAndPermissions) {
    const std::string model = example("four-part.json");
    const std::string target = write("graphs/four.dot", "old\n");
    ASSERT_EQ(::chmod(target.c_str(), 0640), 0);
    fs::create_symlink(target, path("four-link.dot"));
    const Outcome r = run("graph " + model + " -o " + path("four-link.dot"));
    ASSERT_EQ(r.status, 0) << r.err;
    const Outcome to_stdout = run("graph " + model);
    ASSERT_EQ(to_stdout.status, 0) << to_stdout.err;
    EXPECT_TRUE(fs::is_symlink(path("four-link.dot")));
    EXPECT_EQ(slurp(target), to_stdout.out);
    struct stat s {};
    ASSERT_EQ(::stat(target.c_str(), &s), 0);
    EXPECT_EQ(s.st_mode & 0777, 0640u);
    EXPECT_EQ(names_in(path("graphs")), std::vector<std::string>{"four.dot"});
}

TEST_F(OutputFile, AnInterruptedCommandLeavesTheOldFile) {
    // Ctrl-C while the graph is built: the temporary file, made when the command started, goes.
    const std::string model = write("complete16.json", aoplan::testing::complete_product(16));
    const std::string target = write("out/graph.json", "old\n");
    const Outcome r = run_interrupted({"graph", model, "--format", "json", "-o", target}, 300ms);
    EXPECT_EQ(r.status, 130) << r.err;
    EXPECT_EQ(slurp(target), "old\n");
    EXPECT_EQ(names_in(path("out")), std::vector<std::string>{"graph.json"});
}

// With SIGPIPE ignored (as some launchers leave it), a write to a pipe whose reader is gone
// fails with EPIPE instead of killing the writer: the list must stop there, not enumerate the
// 13.7 billion plans of a 12-part complete product.
TEST_F(OutputFile, AListStopsWhenItsReaderIsGone) {
    const std::string model = write("complete12.json", aoplan::testing::complete_product(12));
    for (const std::string& args : {"plan " + model + " --jsonl", "plan " + model, "plan " + model + " --json",
                                    "replace " + model + " --part p0", "replace " + model + " --part p0 --jsonl"}) {
        SCOPED_TRACE(args);
        const auto started = std::chrono::steady_clock::now();
        const std::string script = "trap '' PIPE; { " + std::string(AOPLAN_CLI) + " " + args + " 2>" + path("err") +
                                   "; echo $? >" + path("status") + "; } | head -c 100 >/dev/null";
        const int raw = std::system(script.c_str());
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        ASSERT_TRUE(WIFEXITED(raw)) << raw;
        EXPECT_EQ(slurp(path("status")), "2\n");
        EXPECT_NE(slurp(path("err")).find("standard output: could not be written after"), std::string::npos) << slurp(path("err"));
        EXPECT_LT(seconds, 10.0);
    }
}

}  // namespace
