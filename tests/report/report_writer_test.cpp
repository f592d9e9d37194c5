// The repair report (report/report_writer.hpp): the data the page is drawn from, read back out of
// the HTML, against what the rest of aoplan says of the same plan (the JSON writer's tasks, the
// schedule of cost_model.hpp) and against the brute-force reference (every hyperarc the page
// shows is a task of its node, and an expanded node shows all of them); the meshes' encoding
// against the meshes; the escaping against a hostile part name. The command line's `report`
// (exit statuses, the hand-over to aoplan-import for meshes) at the end.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aoplan/plans/cost_model.hpp"
#include "aoplan/io/json_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/report/mesh_thinning.hpp"
#include "aoplan/report/report_writer.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/tree_ranker.hpp"
#include "reference/brute_force.hpp"
#include "support/cli_fixture.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"

namespace aoplan {
namespace {

using nlohmann::json;

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// The page's data: the JSON of its <script id="aoplan-data"> element.
json page_data(const std::string& html) {
    const std::string open = "<script id=\"aoplan-data\" type=\"application/json\">";
    const std::size_t begin = html.find(open);
    EXPECT_NE(begin, std::string::npos);
    const std::size_t end = html.find("</script>", begin);
    return json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

std::vector<std::uint8_t> unbase64(const std::string& text) {
    static const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::vector<std::uint8_t> out;
    unsigned bits = 0, value = 0;
    for (char c : text) {
        if (c == '=') break;
        value = (value << 6) | static_cast<unsigned>(alphabet.find(c));
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<std::uint8_t>((value >> bits) & 255));
        }
    }
    return out;
}

std::vector<std::string> ids_of(const Model& m, const json& indices) {
    std::vector<std::string> out;
    for (const json& i : indices) out.push_back(m.parts[i.get<std::size_t>()].id);
    return out;
}

reference::Mask mask_of(const json& indices) {
    reference::Mask m = 0;
    for (const json& i : indices) m |= reference::part_bit(i.get<PartIndex>());
    return m;
}

RankedPlan best_repair(const Feasibility& f, const char* part) {
    const CostModel costs(f);
    ReplacePart repair(f, repair_of(PartSet::single(*f.model().find_part(part))));
    RepairRanker ranker(repair, costs, Criterion::time);
    auto best = ranker.next();
    EXPECT_TRUE(best);
    return *best;
}

// Every hyperarc shown is a task of its node in assembly mode (the reference's own loop over
// subsets), and a node shown as expanded has all of them.
void expect_graph_is_the_models(const Model& model, const json& graph, Mode mode, bool some_expanded = true) {
    const json& nodes = graph["nodes"];
    std::vector<std::set<std::pair<reference::Mask, reference::Mask>>> shown(nodes.size());
    for (const json& a : graph["arcs"]) {
        const reference::Mask parent = mask_of(nodes[a[0].get<std::size_t>()]["parts"]);
        const reference::Mask first = mask_of(nodes[a[1].get<std::size_t>()]["parts"]);
        const reference::Mask second = mask_of(nodes[a[2].get<std::size_t>()]["parts"]);
        EXPECT_EQ(first & second, 0u);
        EXPECT_EQ(first | second, parent);
        EXPECT_TRUE(reference::is_task(model, mode, first, second, model.resources))
            << reference::mask_label(model, first) << " | " << reference::mask_label(model, second);
        shown[a[0].get<std::size_t>()].insert(std::minmax(first, second));
    }
    std::size_t expanded = 0;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        if (!nodes[n]["expanded"].get<bool>() || nodes[n]["parts"].size() < 2) continue;
        ++expanded;
        std::set<std::pair<reference::Mask, reference::Mask>> tasks;
        for (auto [a, b] : reference::tasks_of(model, mode, mask_of(nodes[n]["parts"]), model.resources))
            tasks.insert(std::minmax(a, b));
        EXPECT_EQ(shown[n], tasks) << reference::mask_label(model, mask_of(nodes[n]["parts"]));
    }
    if (some_expanded) {
        EXPECT_GT(expanded, 0u);
    }
}

TEST(Report, SatelliteRepairPageHoldsThePlanItsScheduleAndTheGraphAroundIt) {
    const Model model = load_model(testing::examples_dir() + "/satellite.json");
    const Feasibility f(model, model.resources);
    const RankedPlan best = best_repair(f, "M");
    std::ostringstream page;
    ReportOptions options;
    options.title = "replace M";
    options.cost = best.cost.total;
    write_report(page, f, best.plan, options);
    const std::string html = page.str();
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_EQ(occurrences(html, "http://"), 1u) << "only the SVG namespace, never a download";
    EXPECT_EQ(occurrences(html, "https://"), 0u);
    EXPECT_EQ(occurrences(html, "three"), 0u) << "no 3D view without meshes";
    const json data = page_data(html);

    // The steps: the work order of the JSON writer, then the replacements, then the reassembly.
    const json plan = to_json(model, best.plan);
    const json& steps = data["steps"];
    ASSERT_EQ(steps.size(), plan["disassembly"].size() + plan["replacements"].size() + plan["reassembly"].size());
    const json schedule = to_json(evaluate(best.plan, Criterion::makespan, CostModel(f)).schedule);
    std::size_t k = 0;
    for (const char* phase : {"disassembly", "replacement", "reassembly"}) {
        const json& tasks = plan[std::string(phase) == "replacement" ? "replacements" : phase];
        for (std::size_t i = 0; i < tasks.size(); ++i, ++k) {
            const json& s = steps[k];
            EXPECT_EQ(s["phase"], phase);
            EXPECT_EQ(s["start"], schedule[phase][i]["start"]);
            EXPECT_EQ(s["end"], schedule[phase][i]["end"]);
            EXPECT_EQ(s["lane"].get<int>() + 1, schedule[phase][i]["lane"].get<int>());
            EXPECT_DOUBLE_EQ(s["end"].get<double>() - s["start"].get<double>(), s["time"].get<double>());
            if (std::string(phase) == "replacement") {
                EXPECT_EQ(ids_of(model, s["piece"]), tasks[i]["piece"].get<std::vector<std::string>>());
                continue;
            }
            EXPECT_EQ(ids_of(model, s["moving"]), tasks[i]["moving"].get<std::vector<std::string>>());
            EXPECT_EQ(ids_of(model, s["fixed"]), tasks[i]["fixed"].get<std::vector<std::string>>());
            EXPECT_EQ(s["directions"], tasks[i]["directions"]);
            EXPECT_EQ(s["tools"], tasks[i]["requires"].value("tools", json::array()));
            // The step's hyperarc in the graph splits its node into its two sides.
            const json& arc = data["graph"]["arcs"][s["arc"].get<std::size_t>()];
            const json& nodes = data["graph"]["nodes"];
            EXPECT_EQ(mask_of(nodes[arc[0].get<std::size_t>()]["parts"]), mask_of(s["node"]));
            EXPECT_EQ(mask_of(nodes[arc[1].get<std::size_t>()]["parts"]) | mask_of(nodes[arc[2].get<std::size_t>()]["parts"]),
                      mask_of(s["node"]));
        }
    }
    // The satellite's 219 s plan is one lane: each task waits for the one before (schedule_test).
    EXPECT_EQ(data["makespan"], 219.0);
    EXPECT_EQ(data["lanes"], 1);
    EXPECT_EQ(data["graph"]["trees"].size(), 2u);
    EXPECT_EQ(data["graph"]["trees"][0]["arcs"].size(), plan["disassembly"].size());
    expect_graph_is_the_models(model, data["graph"], Mode::assembly);
}

TEST(Report, FullPlanOfEveryTaskOfAChainAndTheGraphWithinItsBudget) {
    testing::Loaded l(testing::chain_product(7));
    AndOrGraph graph(l.feasibility, Mode::assembly);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    const CostModel costs(l.feasibility);
    TreeRanker ranker(space, [&](const PartSet& a, const PartSet& b) { return costs.task_weight(a, b, Mode::assembly, Criterion::time); },
                      Combine::sum);
    const AssemblyPlan plan{Mode::assembly, task_steps(ranker.tree(graph.root(), 0), graph)};
    for (std::size_t budget : {std::size_t(1), std::size_t(8), std::size_t(3000)}) {
        std::ostringstream page;
        ReportOptions options;
        options.max_graph_hyperarcs = budget;
        write_report(page, l.feasibility, plan, options);
        const json data = page_data(page.str());
        EXPECT_EQ(data["steps"].size(), 6u) << "a full plan of 7 parts has 6 tasks";
        EXPECT_EQ(data["kind"], "assembly");
        const std::size_t arcs = data["graph"]["arcs"].size();
        EXPECT_LE(arcs, std::max<std::size_t>(budget, 6)) << budget;
        EXPECT_GE(arcs, 6u);
        expect_graph_is_the_models(l.model, data["graph"], Mode::assembly, budget > 6);
        // A chain of n parts has n - 1 splits at its root: with room, all of them are listed.
        if (budget == 3000) {
            const json& nodes = data["graph"]["nodes"];
            const auto root = std::find_if(nodes.begin(), nodes.end(), [](const json& n) { return n["parts"].size() == 7; });
            ASSERT_NE(root, nodes.end());
            EXPECT_EQ((*root)["arcs"], 6);
            EXPECT_TRUE((*root)["expanded"]);
        }
    }
}

TEST(Report, PartNamesCannotEndTheScriptOrTheTitle) {
    const std::string hostile = "</script><script>alert(1)</script><!--";
    testing::Loaded l(R"({"name": "</title><b>x", "parts": [{"id": "a", "name": ")" + std::string("<\\/script><script>alert(1)<\\/script><!--") +
                      R"("}, {"id": "b"}], "contacts": [{"parts": ["a", "b"]}]})");
    ASSERT_EQ(l.model.parts[0].name, hostile);
    const RankedPlan best = best_repair(l.feasibility, "a");
    std::ostringstream page;
    ReportOptions options;
    options.title = "replace a in " + l.model.name;
    write_report(page, l.feasibility, best.plan, options);
    const std::string html = page.str();
    EXPECT_EQ(occurrences(html, "</script>"), 2u) << "the data's and the page script's own";
    EXPECT_EQ(occurrences(html, "<!--"), 0u);
    EXPECT_EQ(occurrences(html, "</title>"), 1u);
    EXPECT_EQ(page_data(html)["parts"][0]["name"], hostile);
}

// A box as triangles: 8 corners, 12 triangles.
ReportMesh box(float x0, float y0, float z0, float x1, float y1, float z1) {
    ReportMesh m;
    for (int c = 0; c < 8; ++c) m.positions.insert(m.positions.end(), {c & 1 ? x1 : x0, c & 2 ? y1 : y0, c & 4 ? z1 : z0});
    m.triangles = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return m;
}

// A flat square of n x n cells, each two triangles, over [0, 1]^2 at height z.
ReportMesh grid(std::size_t n, float z) {
    ReportMesh m;
    for (std::size_t i = 0; i <= n; ++i)
        for (std::size_t j = 0; j <= n; ++j) m.positions.insert(m.positions.end(), {float(i) / n, float(j) / n, z});
    auto at = [n](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            m.triangles.insert(m.triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    return m;
}

TEST(Report, MeshesAreQuantisedToSixteenBitsOverTheProductsBox) {
    testing::Loaded l(testing::chain_product(2));
    const RankedPlan best = best_repair(l.feasibility, "p1");
    ReportOptions options;
    options.meshes = {box(0, 0, 0, 1, 1, 1), box(1, 0.25f, 0.25f, 3, 0.75f, 0.75f)};
    options.three_js = "/* three.js stand-in */";
    std::ostringstream page;
    write_report(page, l.feasibility, best.plan, options);
    EXPECT_EQ(occurrences(page.str(), "/* three.js stand-in */"), 1u);
    const json meshes = page_data(page.str())["meshes"];
    ASSERT_EQ(meshes["parts"].size(), 2u);
    EXPECT_EQ(meshes["triangles"], 24);
    EXPECT_EQ(meshes["cell"], 0.0) << "small meshes are not thinned";
    for (std::size_t p = 0; p < 2; ++p) {
        const std::vector<std::uint8_t> bytes = unbase64(meshes["parts"][p]["positions"]);
        ASSERT_EQ(bytes.size(), options.meshes[p].positions.size() * 2);
        for (std::size_t v = 0; v < options.meshes[p].positions.size(); ++v) {
            const unsigned q = bytes[2 * v] | (bytes[2 * v + 1] << 8);  // little-endian, as the page reads it
            const double x = meshes["origin"][v % 3].get<double>() + q * meshes["step"][v % 3].get<double>();
            EXPECT_NEAR(x, options.meshes[p].positions[v], meshes["step"][v % 3].get<double>() / 2 + 1e-7);
        }
        const std::vector<std::uint8_t> index = unbase64(meshes["parts"][p]["indices"]);
        ASSERT_EQ(index.size(), options.meshes[p].triangles.size() * 2);
        for (std::size_t t = 0; t < options.meshes[p].triangles.size(); ++t)
            EXPECT_EQ(index[2 * t] | (index[2 * t + 1] << 8), static_cast<int>(options.meshes[p].triangles[t]));
    }
    // The box of both is [0, 3] x [0, 1] x [0, 1].
    EXPECT_EQ(meshes["origin"], json::array({0.0, 0.0, 0.0}));
    EXPECT_DOUBLE_EQ(meshes["step"][0].get<double>(), 3.0 / 65535);
}

TEST(Report, MeshesThatAreNotWholeFiniteAndInRangeAreRefused) {
    testing::Loaded l(testing::chain_product(2));
    const RankedPlan best = best_repair(l.feasibility, "p1");
    const auto refused = [&](ReportMesh second) {
        ReportOptions options;
        options.meshes = {box(0, 0, 0, 1, 1, 1), std::move(second)};
        options.three_js = "/* three.js stand-in */";
        std::ostringstream page;
        EXPECT_THROW(write_report(page, l.feasibility, best.plan, options), std::invalid_argument);
    };
    ReportMesh out_of_range = box(1, 0, 0, 2, 1, 1);
    out_of_range.triangles[4] = static_cast<std::uint32_t>(out_of_range.positions.size() / 3);  // one past the last
    refused(out_of_range);
    ReportMesh not_finite = box(1, 0, 0, 2, 1, 1);
    not_finite.positions[7] = std::numeric_limits<float>::quiet_NaN();
    refused(not_finite);
    ReportMesh torn = box(1, 0, 0, 2, 1, 1);
    torn.triangles.pop_back();
    refused(torn);
    // The same box whole is taken.
    ReportOptions options;
    options.meshes = {box(0, 0, 0, 1, 1, 1), box(1, 0, 0, 2, 1, 1)};
    options.three_js = "/* three.js stand-in */";
    std::ostringstream page;
    EXPECT_NO_THROW(write_report(page, l.feasibility, best.plan, options));
}

TEST(Report, ThinningKeepsSmallMeshesAndBringsLargeOnesUnderTheBudget) {
    std::vector<ReportMesh> small = {box(0, 0, 0, 1, 1, 1)};
    EXPECT_EQ(thin_meshes(small, 12), 0.0);
    EXPECT_EQ(small[0].triangles.size(), 36u);
    // Two fine grids, 2 x 80 x 80 x 2 = 25,600 triangles, into 4,000.
    std::vector<ReportMesh> fine = {grid(80, 0), grid(80, 0.5f)};
    const double cell = thin_meshes(fine, 4000);
    ASSERT_GT(cell, 0.0);
    std::size_t triangles = 0;
    for (const ReportMesh& m : fine) {
        triangles += m.triangles.size() / 3;
        for (std::uint32_t i : m.triangles) EXPECT_LT(i, m.positions.size() / 3);
        // Clustered vertices are cell means: still inside the square, within a cell of its edge.
        float lo = 1, hi = 0;
        for (std::size_t v = 0; v < m.positions.size(); v += 3) {
            lo = std::min(lo, m.positions[v]);
            hi = std::max(hi, m.positions[v]);
        }
        EXPECT_GE(lo, 0.0f);
        EXPECT_LE(hi, 1.0f);
        EXPECT_LE(lo, cell);
        EXPECT_GE(hi, 1 - cell);
    }
    EXPECT_LE(triangles, 4000u);
    // The finest grid that fits: half its cell would not have.
    std::vector<ReportMesh> finer = {grid(80, 0), grid(80, 0.5f)};
    std::size_t at_half = 0;
    const float origin[3] = {0, 0, 0};
    for (const ReportMesh& m : finer) at_half += cluster_vertices(m, origin, cell / 2).triangles.size() / 3;
    EXPECT_GT(at_half, 4000u);
    // A cell far below the spacing changes nothing.
    const ReportMesh same = cluster_vertices(grid(4, 0), origin, 1e-4);
    EXPECT_EQ(same.triangles, grid(4, 0).triangles);
}

using testing::Outcome;
class ReportCli : public testing::CliFixture {};

TEST_F(ReportCli, WritesTheBestPlanOrSaysWhyNot) {
    const std::string satellite = example("satellite.json");
    Outcome r = run("report " + satellite + " --part M -o " + path("m.html"));
    ASSERT_EQ(r.status, 0) << r.err;
    const json data = page_data(testing::slurp(path("m.html")));
    EXPECT_EQ(r.out, path("m.html") + ": Replace M in satellite equipment: 5 steps; the graph around the plan: " +
                         std::to_string(data["graph"]["nodes"].size()) + " nodes, " +
                         std::to_string(data["graph"]["arcs"].size()) + " hyperarcs\n");
    const json best = json::parse(run("replace " + satellite + " --part M --best --json").out);
    EXPECT_EQ(data["steps"].size(),
              best["plan"]["disassembly"].size() + best["plan"]["replacements"].size() + best["plan"]["reassembly"].size());
    EXPECT_EQ(data["cost"], best["cost"]);
    // The criterion chooses the plan: the page's cost is the ranking's.
    r = run("report " + satellite + " --part M --criterion tasks -o " + path("t.html"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(page_data(testing::slurp(path("t.html")))["cost"],
              json::parse(run("replace " + satellite + " --part M --best --criterion tasks --json").out)["cost"]);
    r = run("report " + satellite + " --mode assembly -o " + path("a.html"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(page_data(testing::slurp(path("a.html")))["steps"].size(), 4u) << "5 parts, 4 tasks";

    EXPECT_EQ(run("report " + satellite + " -o " + path("x.html")).status, 2);
    r = run("report " + satellite + " --part M --mode assembly -o " + path("x.html"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
    r = run("report " + satellite + " --part Q -o " + path("x.html"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("unknown part \"Q\""), std::string::npos) << r.err;
    r = run("report " + satellite + " --part M -o " + satellite);
    EXPECT_EQ(r.status, 2) << "the output may not overwrite the model";
    EXPECT_FALSE(std::filesystem::exists(path("x.html")));
    // No full plan of sparse40 exists (examples/README.md).
    r = run("report " + example("sparse40.json") + " --mode assembly -o " + path("s.html"));
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(path("s.html")));
}

TEST_F(ReportCli, AModelWithMeshesGetsTheThreeDimensionalView) {
    // Two boxes side by side as OBJ files, imported as import-meshes does.
    auto obj = [](double x0, double x1) {
        std::string text;
        for (int c = 0; c < 8; ++c) text += "v " + std::to_string(c & 1 ? x1 : x0) + " " + std::to_string(c & 2 ? 1 : 0) + " " + std::to_string(c & 4 ? 1 : 0) + "\n";
        for (const char* f : {"1 3 2", "2 3 4", "5 6 7", "6 8 7", "1 2 5", "2 6 5", "3 7 4", "4 7 8", "1 5 3", "3 5 7", "2 4 6", "4 8 6"})
            text += std::string("f ") + f + "\n";
        return text;
    };
    write("meshes/a.obj", obj(0, 1));
    write("meshes/b.obj", obj(1, 2));
    std::filesystem::create_directories(path("model"));
    Outcome r = run("import-meshes " + path("meshes") + " -o " + path("model/two.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    r = run("report " + path("model/two.json") + " --part b -o " + path("two.html"));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string html = testing::slurp(path("two.html"));
    const json meshes = page_data(html)["meshes"];
    ASSERT_TRUE(meshes.is_object());
    EXPECT_EQ(meshes["triangles"], 24);
    EXPECT_NE(r.out.find("; 3D view: 2 meshes, 24 triangles\n"), std::string::npos) << r.out;
    EXPECT_NE(html.find("OrbitControls"), std::string::npos);
    r = run("report " + path("model/two.json") + " --part b --no-3d -o " + path("flat.html"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(page_data(testing::slurp(path("flat.html")))["meshes"].is_null());
    // Standard input, once read, cannot be handed to aoplan-import.
    r = run("report - --part b -o " + path("stdin.html") + " < " + path("model/two.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("give the model as a file, or --no-3d"), std::string::npos) << r.err;
    // A mesh that is gone is an error naming it.
    std::filesystem::remove(path("meshes/b.obj"));
    r = run("report " + path("model/two.json") + " --part b -o " + path("gone.html"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("b.obj"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace aoplan
