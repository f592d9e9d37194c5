// The model writer: what it writes loads back into the same model, and parts keep their mesh.

#include <gtest/gtest.h>

#include "aoplan/import/direction_set.hpp"
#include "aoplan/import/model_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "support/products.hpp"

namespace {

using namespace aoplan;
using namespace aoplan::import;

TEST(ModelWriter, ExamplesSurviveARoundTrip) {
    for (const char* name : {"satellite.json", "four-part.json"}) {
        SCOPED_TRACE(name);
        const Model m = load_model(aoplan::testing::examples_dir() + "/" + name);
        const std::string once = model_text(m);
        const Model back = parse_model(once, "back.json");
        EXPECT_EQ(model_text(back), once);
        EXPECT_EQ(back.part_count(), m.part_count());
        EXPECT_EQ(back.attachments.size(), m.attachments.size());
        EXPECT_EQ(back.tasks.size(), m.tasks.size());
        EXPECT_EQ(back.spares, m.spares);
        EXPECT_EQ(back.resources, m.resources);
    }
}

TEST(ModelWriter, MeshKeyAndCubeDirections) {
    Model m;
    m.directions = cube_directions();
    m.opposite = opposites(m.directions);
    // Built through a helper: g++ 12 warns falsely (-Wrestrict) on short literals assigned
    // into a resized vector's strings.
    auto part = [](std::string id, std::string name, std::string mesh) {
        Part p;
        p.id = std::move(id);
        p.name = std::move(name);
        p.mesh = std::move(mesh);
        return p;
    };
    m.parts.push_back(part("a", "frame", "meshes/a.obj"));
    m.parts.push_back(part("b", "", ""));
    m.contacts.push_back({0, 1, std::vector<DirectionIndex>{0, 6}});
    const std::string text = model_text(m);
    EXPECT_NE(text.find(R"("+x+y": [1,1,0])"), std::string::npos) << text;
    EXPECT_NE(text.find(R"({"id":"a","name":"frame","mesh":"meshes/a.obj"})"), std::string::npos) << text;
    const Model back = parse_model(text, "m.json");
    EXPECT_EQ(back.parts[0].mesh, "meshes/a.obj");
    EXPECT_EQ(back.directions.size(), 26u);
    // Reading sorts the direction names; from then on the text is stable.
    const std::string again = model_text(back);
    EXPECT_EQ(model_text(parse_model(again, "again.json")), again);
    // The six axes are the default and are left out.
    m.directions = axis_directions();
    m.opposite = opposites(m.directions);
    m.contacts[0].free = std::vector<DirectionIndex>{0, 4};
    EXPECT_EQ(model_text(m).find("directions"), std::string::npos);
}

TEST(ModelWriter, GravityAndFixtureSurviveARoundTrip) {
    Model m;
    m.directions = cube_directions();
    m.opposite = opposites(m.directions);
    m.parts.resize(3);
    m.parts[0].id = "base";
    m.parts[1].id = "lid";
    m.parts[2].id = "pin";
    m.contacts.push_back({0, 1, std::nullopt});
    m.contacts.push_back({1, 2, std::nullopt});
    EXPECT_EQ(model_text(m).find("gravity"), std::string::npos);
    EXPECT_EQ(model_text(m).find("fixture"), std::string::npos);
    m.gravity = *m.find_direction("-x-y");
    m.fixture = 1;
    const std::string text = model_text(m);
    EXPECT_NE(text.find("\n  \"gravity\": \"-x-y\",\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n  \"fixture\": \"lid\"\n"), std::string::npos) << text;
    // Reading sorts the direction names, so the index changes; the name must not.
    const Model back = parse_model(text, "back.json");
    ASSERT_TRUE(back.gravity.has_value());
    ASSERT_TRUE(back.fixture.has_value());
    EXPECT_EQ(back.directions[*back.gravity].name, "-x-y");
    EXPECT_EQ(back.parts[*back.fixture].id, "lid");
    EXPECT_EQ(model_text(back), model_text(parse_model(model_text(back), "again.json")));
}

}  // namespace
