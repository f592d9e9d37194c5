// Every class of bad input of DESIGN §2 gets an InputError naming the file, the place and
// the problem; and what is valid loads to what it says.

#include <filesystem>

#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/io/model_loader.hpp"

namespace aoplan {
namespace {

struct Expected {
    const char* place;
    const char* words;
};

void expect_error(const std::string& text, Expected e) {
    try {
        (void)parse_model(text, "m.json");
        ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& err) {
        EXPECT_EQ(err.file(), "m.json");
        EXPECT_EQ(err.place(), e.place) << err.what();
        EXPECT_NE(std::string(err.what()).find(e.words), std::string::npos) << err.what();
    }
}

const std::string parts = R"("parts": [{"id": "A"}, {"id": "B"}, {"id": "C"}])";

std::string model(const std::string& rest) { return "{" + parts + (rest.empty() ? "" : ", " + rest) + "}"; }

TEST(ModelLoader, LoadsWhatItSays) {
    const Model m = parse_model(model(R"("name": "n",
        "contacts": [{"parts": ["A", "B"], "free": ["+z", "-x"]}, {"parts": ["B", "C"]}],
        "blocking": [{"part": "C", "by": "A", "directions": ["+y"]}],
        "attachments": [{"id": "s", "type": "screw", "parts": ["A", "B", "C"], "permanent": true,
                         "requires": {"disassembly": {"torque": 2, "tools": ["t"]}}}],
        "tasks": [{"split": [["A"], ["B", "C"]], "feasible": true, "requires": {"assembly": {"force": 3}}}],
        "unstable": [["B", "C"]], "spares": ["A"], "spare_modules": [["B", "C"]],
        "resources": {"torque": 5, "tools": ["t"]})"),
                                "m.json");
    EXPECT_EQ(m.name, "n");
    ASSERT_EQ(m.parts.size(), 3u);
    ASSERT_EQ(m.directions.size(), 6u);
    EXPECT_EQ(m.directions[m.opposite[*m.find_direction("+z")]].name, "-z");
    ASSERT_EQ(m.contacts.size(), 2u);
    ASSERT_TRUE(m.contacts[0].free);
    EXPECT_EQ(m.contacts[0].free->size(), 2u);
    EXPECT_FALSE(m.contacts[1].free);
    EXPECT_EQ(m.blocking[0].part, 2u);
    EXPECT_EQ(m.blocking[0].by, 0u);
    EXPECT_TRUE(m.attachments[0].permanent);
    EXPECT_EQ(m.attachments[0].parts.size(), 3u);
    EXPECT_EQ(m.attachments[0].requirements.disassembly.quantities.at("torque"), 2.0);
    EXPECT_TRUE(m.attachments[0].requirements.assembly.empty());
    EXPECT_EQ(m.tasks[0].feasible, true);
    EXPECT_EQ(m.tasks[0].requirements.assembly.quantities.at("force"), 3.0);
    EXPECT_EQ(m.unstable.size(), 1u);
    EXPECT_TRUE(m.spares.contains(0));
    EXPECT_EQ(m.spare_modules.size(), 1u);
    ASSERT_TRUE(m.resources);
    EXPECT_EQ(m.resources->tools.count("t"), 1u);
}

TEST(ModelLoader, CustomDirectionsMustBeClosedUnderNegation) {
    const Model m = parse_model(model(R"("directions": {"up": [0, 0, 2], "down": [0, 0, -1]})"), "m.json");
    EXPECT_EQ(m.directions.size(), 2u);
    EXPECT_EQ(m.opposite[0], 1u);
    expect_error(model(R"("directions": {"up": [0, 0, 1], "side": [1, 0, 0], "down": [0, 0, -1]})"),
                 {"/directions/side", "not closed under negation"});
    expect_error(model(R"("directions": {"up": [0, 0, 0]})"), {"/directions/up", "zero vector"});
    expect_error(model(R"("directions": {"up": [0, 0, 1], "down": [0, 0, -1], "up2": [0, 0, 3]})"),
                 {"/directions/up2", "same as"});
    expect_error(model(R"("directions": {"up": [0, 1]})"), {"/directions/up", "vector"});
}

TEST(ModelLoader, SyntaxErrorsGiveLineAndColumn) {
    expect_error("{\n  \"parts\": [\n    {\"id\": \"A\"},\n  ]\n}", {"line 4, column 3", "syntax error"});
    expect_error("", {"line 1, column 1", "syntax error"});
}

TEST(ModelLoader, RefusesEachKindOfBadInput) {
    expect_error(R"([1, 2])", {"/", "expected an object"});
    expect_error(R"({"name": "x"})", {"/", "missing \"parts\""});
    expect_error(R"({"parts": []})", {"/parts", "at least one part"});
    expect_error(model(R"("colour": "red")"), {"/colour", "unknown key"});
    expect_error(R"({"parts": [{"id": "A", "mass": 3}]})", {"/parts/0/mass", "unknown key"});
    expect_error(R"({"parts": [{"id": ""}]})", {"/parts/0/id", "empty part id"});
    expect_error(R"({"parts": [{"id": 7}]})", {"/parts/0/id", "expected a string"});
    expect_error(R"({"parts": [{"id": "A"}, {"id": "A"}]})", {"/parts/1/id", "duplicate part id"});
    expect_error(model(R"("contacts": [{"parts": ["A", "Q"]}])"), {"/contacts/0/parts/1", "unknown part \"Q\""});
    expect_error(model(R"("contacts": [{"parts": ["A", "A"]}])"), {"/contacts/0/parts", "itself"});
    expect_error(model(R"("contacts": [{"parts": ["A", "B", "C"]}])"), {"/contacts/0/parts", "two part ids"});
    expect_error(model(R"("contacts": [{"parts": ["A", "B"]}, {"parts": ["B", "A"]}])"),
                 {"/contacts/1/parts", "second contact"});
    expect_error(model(R"("contacts": [{"parts": ["A", "B"], "free": ["+w"]}])"),
                 {"/contacts/0/free/0", "unknown direction \"+w\""});
    expect_error(model(R"("contacts": [{"parts": ["A", "B"], "free": ["+x", "+x"]}])"),
                 {"/contacts/0/free/1", "listed twice"});
    expect_error(model(R"("blocking": [{"part": "A", "by": "A", "directions": ["+x"]}])"), {"/blocking/0", "itself"});
    expect_error(model(R"("blocking": [{"part": "A", "by": "B"}])"), {"/blocking/0", "missing \"directions\""});
    expect_error(model(R"("blocking": [{"part": "A", "by": "B", "directions": []}])"),
                 {"/blocking/0/directions", "no directions"});
    expect_error(model(R"("attachments": [{"id": "s", "parts": ["A"]}])"), {"/attachments/0/parts", "at least 2"});
    expect_error(model(R"("attachments": [{"id": "s", "parts": ["A", "B"]}, {"id": "s", "parts": ["B", "C"]}])"),
                 {"/attachments/1/id", "duplicate attachment id"});
    expect_error(model(R"("attachments": [{"parts": ["A", "B"], "permanent": "yes"}])"),
                 {"/attachments/0/permanent", "true or false"});
    expect_error(model(R"("attachments": [{"parts": ["A", "B"], "requires": {"disassembly": {"torque": -1}}}])"),
                 {"/attachments/0/requires/disassembly/torque", "negative quantity"});
    expect_error(model(R"("attachments": [{"parts": ["A", "B"], "requires": {"repair": {}}}])"),
                 {"/attachments/0/requires/repair", "unknown key"});
    expect_error(model(R"("attachments": [{"parts": ["A", "B"], "requires": {"assembly": {"tools": "hex"}}}])"),
                 {"/attachments/0/requires/assembly/tools", "expected an array"});
    expect_error(model(R"("attachments": [{"parts": ["A", "B"], "requires": {"assembly": {"torque": "high"}}}])"),
                 {"/attachments/0/requires/assembly/torque", "expected a number"});
    expect_error(model(R"("tasks": [{"split": [["A", "B"], ["B", "C"]]}])"), {"/tasks/0/split", "overlap"});
    expect_error(model(R"("tasks": [{"split": [["A"], []]}])"), {"/tasks/0/split/1", "at least 1"});
    expect_error(model(R"("tasks": [{"split": [["A"], ["B"]]}, {"split": [["B"], ["A"]], "feasible": false}])"),
                 {"/tasks/1/split", "second annotation"});
    expect_error(model(R"("unstable": [["A"]])"), {"/unstable/0", "single part"});
    expect_error(model(R"("unstable": [["A", "B", "C"]])"), {"/unstable/0", "whole product"});
    expect_error(model(R"("spares": ["Z"])"), {"/spares/0", "unknown part"});
    expect_error(model(R"("spare_modules": [["A"]])"), {"/spare_modules/0", "spare part"});
    expect_error(model(R"("resources": {"torque": -2})"), {"/resources/torque", "negative quantity"});
    expect_error(model(R"("resources": {"torque": 1, "torque": 2})"), {"/resources/torque", "duplicate key"});
}

TEST(ModelLoader, NumbersBeyondADoubleAreInputErrors) {
    // 1e400 overflows the parser (nlohmann's out_of_range 406, not a parse_error).
    expect_error("1e400", {"line 1, column 1", "the number 1e400 is too large"});
    expect_error(model(R"("resources": {"torque": -1e999})"), {"line 1, column 76", "the number -1e999 is too large"});
    try {
        (void)parse_resources("{\"torque\":\n 2e308}", "r.json");
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "r.json: line 2, column 2: the number 2e308 is too large");
    }
}

TEST(ModelLoader, DirectoriesAndEndlessFilesAreInputErrors) {
    const std::string dir = ::testing::TempDir();
    try {
        (void)load_model(dir);
        ADD_FAILURE() << "accepted a directory";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), dir);
        EXPECT_NE(std::string(e.what()).find("is a directory, not a file"), std::string::npos) << e.what();
    }
    // An endless input stops at the bound (256 MiB) instead of being read forever.
    if (!std::filesystem::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
    try {
        (void)load_resources("/dev/zero");
        ADD_FAILURE() << "read /dev/zero to its end";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "/dev/zero: larger than 256 MiB: not a model, resources, state or matrix file");
    }
}

TEST(ModelLoader, PhysicalSetupAndStock) {
    expect_error(model(R"("gravity": "down")"), {"/gravity", "unknown direction \"down\""});
    expect_error(model(R"("fixture": "Q")"), {"/fixture", "unknown part \"Q\""});
    expect_error(model(R"("attachments": [{"parts": ["A", "B"], "covered_by": ["A"]}])"),
                 {"/attachments/0/covered_by", "its own part A"});
    expect_error(model(R"("attachments": [{"parts": ["A", "B"], "covered_by": []}])"),
                 {"/attachments/0/covered_by", "at least 1"});
    expect_error(R"({"parts": [{"id": "A", "type": "A"}, {"id": "B"}], "spares": ["A"]})", {"/spares/0", "more than one of a part id, a part type"});
    expect_error(model(R"("spares": ["cell"])"), {"/spares/0", "unknown part or part type \"cell\""});
    expect_error(model(R"("spares": ["A"], "stock": {"B": 1})"), {"/stock", "\"A\" is in \"spares\" but not in \"stock\""});
    expect_error(model(R"("stock": {"A": -1})"), {"/stock/A", "negative"});
    expect_error(model(R"("stock": {"A": 1.5})"), {"/stock/A", "whole number"});
    expect_error(R"({"parts": [{"id": "A", "consumable": 1}]})", {"/parts/0/consumable", "true or false"});
    expect_error(model(R"("attachments": [{"parts": ["A", "B"], "single_use": "no"}])"),
                 {"/attachments/0/single_use", "true or false"});
    expect_error(model(R"("stock": {"rivet": 1})"), {"/stock/rivet", "unknown part, part type or single-use attachment type"});
    // Types expand in spares; stock counts replace the one-per-entry default.
    const Model m = parse_model(R"({"parts": [{"id": "A", "type": "cell"}, {"id": "B", "type": "cell"}, {"id": "C"}],
                                    "gravity": "-y", "fixture": "C", "spares": ["cell", "C"], "stock": {"cell": 3, "C": 0}})",
                                "m.json");
    EXPECT_EQ(m.spares, PartSet::first(2));
    EXPECT_EQ(*m.gravity, *m.find_direction("-y"));
    EXPECT_EQ(*m.fixture, 2u);
    ASSERT_EQ(m.stock.size(), 2u);
    EXPECT_EQ(m.stock[*m.stock_of(1)].count, 3u);
    EXPECT_EQ(m.stock[*m.stock_of(2)].count, 0u);
}

TEST(ModelLoader, CostsAndTimes) {
    const Model d = parse_model(model(""), "m.json");
    EXPECT_EQ(d.costs.task[Mode::assembly], 1.0);  // defaults of DESIGN §9
    EXPECT_EQ(d.costs.task[Mode::disassembly], 1.0);
    EXPECT_EQ(d.costs.replace, 0.0);
    const Model m = parse_model(model(R"("costs": {"task": {"assembly": 2}, "replace": 30, "tool_change": 5, "direction_change": 1.5},
        "attachments": [{"parts": ["A", "B"], "time": {"disassembly": 12}}],
        "tasks": [{"split": [["A"], ["B"]], "time": {"assembly": 4, "disassembly": 3}}])"),
                                "m.json");
    EXPECT_EQ(m.costs.task[Mode::assembly], 2.0);
    EXPECT_EQ(m.costs.task[Mode::disassembly], 1.0);  // not given: stays the default
    EXPECT_EQ(m.costs.replace, 30.0);
    EXPECT_EQ(m.costs.tool_change, 5.0);
    EXPECT_EQ(m.costs.direction_change, 1.5);
    EXPECT_EQ(m.attachments[0].time[Mode::disassembly], 12.0);
    EXPECT_EQ(m.attachments[0].time[Mode::assembly], 0.0);
    EXPECT_EQ(m.tasks[0].time[Mode::assembly], 4.0);
    expect_error(model(R"("costs": {"replace": -1})"), {"/costs/replace", "negative time"});
    expect_error(model(R"("costs": {"task": {"assembly": -2}})"), {"/costs/task/assembly", "negative time"});
    expect_error(model(R"("costs": {"setup": 3})"), {"/costs/setup", "unknown key"});
    expect_error(model(R"("attachments": [{"parts": ["A", "B"], "time": {"disassembly": -3}}])"),
                 {"/attachments/0/time/disassembly", "negative time"});
    expect_error(model(R"("tasks": [{"split": [["A"], ["B"]], "time": {"assembly": "slow"}}])"),
                 {"/tasks/0/time/assembly", "expected a number"});
}

// A contact's `free` list and a blocking entry that deny each other are refused, read from
// either side (a blocked by b along d is b blocked by a along -d), naming both places.
TEST(ModelLoader, ContradictionsBetweenContactsAndBlockingAreInputErrors) {
    const std::string contact = R"("contacts": [{"parts": ["B", "C"]}, {"parts": ["A", "B"], "free": ["-x", "+z"]}], )";
    expect_error(model(contact + R"("blocking": [{"part": "A", "by": "B", "directions": ["+y", "+z"]}])"),
                 {"/blocking/0/directions/1",
                  "\"A\" blocked by \"B\" along +z contradicts /contacts/1/free/1, where \"A\" may leave \"B\" along +z"});
    expect_error(model(contact + R"("blocking": [{"part": "C", "by": "A", "directions": ["+y"]},
                                                 {"part": "B", "by": "A", "directions": ["+x"]}])"),
                 {"/blocking/1/directions/0",
                  "\"B\" blocked by \"A\" along +x contradicts /contacts/1/free/0, where \"A\" may leave \"B\" along -x "
                  "(and so \"B\" may leave \"A\" along +x)"});
    // What the contact blocks anyway, the other way round, or a contact without `free`: no contradiction.
    for (const char* blocking : {R"([{"part": "A", "by": "B", "directions": ["+x", "-z"]}])",
                                 R"([{"part": "B", "by": "A", "directions": ["+z", "-x"]}])",
                                 R"([{"part": "B", "by": "C", "directions": ["+z"]}, {"part": "C", "by": "B", "directions": ["+z"]}])"}) {
        SCOPED_TRACE(blocking);
        EXPECT_NO_THROW((void)parse_model(model(contact + "\"blocking\": " + blocking), "m.json"));
    }
}

TEST(ModelLoader, TheSameSubassemblyTwiceIsAnInputError) {
    expect_error(model(R"("contacts": [{"parts": ["A", "B"]}, {"parts": ["B", "C"]}], "unstable": [["A", "B"], ["B", "A"]])"),
                 {"/unstable/1", "the same subassembly as /unstable/0"});
    expect_error(model(R"("contacts": [{"parts": ["A", "B"]}], "spare_modules": [["A", "B"], ["B", "A"]])"),
                 {"/spare_modules/1", "the same module as /spare_modules/0"});
}

// Unknown names come with the nearest known ones: ignoring case first, then a typo away.
TEST(ModelLoader, UnknownNamesSuggestTheNearest) {
    expect_error(model(R"("contacts": [{"parts": ["a", "B"]}])"), {"/contacts/0/parts/0", "unknown part \"a\" (did you mean \"A\"?)"});
    expect_error(model(R"("contacts": [{"parts": ["Q", "B"]}])"), {"/contacts/0/parts/0", "unknown part \"Q\""});
    expect_error(model(R"("gravity": "+Z")"), {"/gravity", "unknown direction \"+Z\" (did you mean \"+z\"?)"});
    expect_error(model(R"("contact": [])"), {"/contact", "unknown key \"contact\" (did you mean \"contacts\"?)"});
    expect_error(model(R"("colour": "red")"), {"/colour", "unknown key \"colour\" (allowed: name, directions"});
    expect_error(model(R"("spares": ["b"])"), {"/spares/0", "unknown part or part type \"b\" (did you mean \"B\"?)"});
}

TEST(ModelLoader, ResourcesFiles) {
    const Resources r = parse_resources(R"({"torque": 3, "tools": ["a", "b"]})", "r.json");
    EXPECT_EQ(r.quantities.at("torque"), 3.0);
    EXPECT_EQ(r.tools.size(), 2u);
    try {
        (void)parse_resources(R"({"tools": [1]})", "r.json");
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_EQ(e.place(), "/tools/0");
    }
    EXPECT_THROW((void)load_resources("/nonexistent/r.json"), InputError);
}

}  // namespace
}  // namespace aoplan
