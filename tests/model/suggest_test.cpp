// The helpers behind the command-line habits: "did you mean" hints, abbreviated part lists and
// attachment names that do not say their kind twice.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aoplan/io/model_loader.hpp"
#include "aoplan/model/model.hpp"
#include "aoplan/model/suggest.hpp"

namespace aoplan {
namespace {

using Words = std::vector<std::string>;

const Words commands{"count", "plan", "replace", "replan", "graph", "check", "import-matrices", "import-meshes"};

TEST(Suggest, TyposFindTheWordMeant) {
    EXPECT_EQ(nearest_words("repalce", commands), Words{"replace"});  // a swap is one edit
    EXPECT_EQ(nearest_words("chek", commands), Words{"check"});
    EXPECT_EQ(nearest_words("graphs", commands), Words{"graph"});
    EXPECT_EQ(nearest_words("import", commands), (Words{"import-matrices", "import-meshes"}));  // a prefix
    EXPECT_EQ(nearest_words("frobnicate", commands), Words{});
}

TEST(Suggest, CaseComesFirstThenDistance) {
    const Words ids{"M", "m1", "P", "p0", "p1"};
    EXPECT_EQ(nearest_words("m", ids), Words{"M"});    // not "m1", one insertion away
    EXPECT_EQ(nearest_words("P1", ids), Words{"p1"});  // not "p0", one edit away
    EXPECT_EQ(nearest_words("p2", ids), (Words{"P", "p0", "p1"}));  // all one edit away, in the model's order
    // One character is too short for a typo: "Q" is not taken for every one-letter id.
    EXPECT_EQ(nearest_words("Q", ids), Words{});
}

TEST(Suggest, Phrases) {
    EXPECT_EQ(did_you_mean("m", {"M", "F"}), " (did you mean \"M\"?)");
    EXPECT_EQ(did_you_mean("p2", {"p0", "p1", "p3"}), " (did you mean \"p0\", \"p1\" or \"p3\"?)");
    EXPECT_EQ(did_you_mean("zzz", {"M"}), "");
}

Model parts(std::size_t n) {
    std::string text = R"({"parts": [)";
    for (std::size_t i = 0; i < n; ++i) text += fmt::format("{}{{\"id\": \"p{}\"}}", i ? ", " : "", i);
    return parse_model(text + "]}", "m.json");
}

TEST(BriefLabels, LongSetsShowTheirEndsAndTheirSize) {
    const Model twelve = parts(12);
    EXPECT_EQ(twelve.braced(twelve.all_parts()), "{p0 p1 p2 p3 p4 p5 p6 p7 p8 p9 p10 p11}");
    const Model forty = parts(40);
    PartSet most = forty.all_parts();
    most.erase(0);
    EXPECT_EQ(forty.braced(most), "{p1 p2 p3 p4 p5 p6 \u2026 p38 p39} (39 parts)");
    EXPECT_EQ(forty.brief_label(forty.all_parts(), ", "), "p0, p1, p2, p3, p4, p5, \u2026, p38, p39");
    EXPECT_NE(forty.label(most).find(" p20 "), std::string::npos);  // the full label stays whole
}

TEST(AttachmentNames, TheIdMaySayTheType) {
    auto says = [](const char* id, const char* type) {
        Attachment a;
        a.id = id;
        a.type = type;
        return names_its_type(a);
    };
    EXPECT_TRUE(says("glue", "glue"));
    EXPECT_TRUE(says("lens-glue", "glue"));
    EXPECT_TRUE(says("screws-P", "screw"));
    EXPECT_TRUE(says("Bolts_M", "bolt"));
    EXPECT_TRUE(says("a0", ""));
    EXPECT_FALSE(says("plug-fan", "connector"));
    EXPECT_FALSE(says("paste", "thermal paste"));
    EXPECT_FALSE(says("gluestick", "glue"));  // a word, not a part of one
}

}  // namespace
}  // namespace aoplan
