#pragma once
// The repair report (`aoplan report`): one self-contained HTML page that a maintenance planner
// opens from disk, with no network and no server: the work order step by step, a Gantt chart
// of the schedule, the AND/OR graph around the chosen plan (laid out by the page itself, a
// node's alternatives shown on a click) and, when the parts' meshes are given, a 3D view that
// animates each step. The page's script and style are compiled in (src/report/report.js,
// report.css); three.js is handed in by the caller (docs/DECISIONS.md, "The repair report").

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "aoplan/plans/cost_model.hpp"
#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/plans/plan.hpp"

namespace aoplan {

// A part's surface in the model's frame, in the assembled pose.
struct ReportMesh {
    std::vector<float> positions;           // x y z per vertex
    std::vector<std::uint32_t> triangles;   // three vertex indices per triangle
};

struct ReportOptions {
    std::string title;              // e.g. "replace 03 in lack"
    Criterion criterion = Criterion::time;  // the criterion the plan was chosen by
    double cost = 0;                // its cost under that criterion
    bool proven_optimal = true;
    // One per part of the model, or none (then the page has no 3D view). Meshes over
    // `max_mesh_triangles` triangles in all are thinned by vertex clustering (mesh_thinning.hpp),
    // and every vertex is stored in 16 bits per coordinate over the product's bounding box.
    std::vector<ReportMesh> meshes;
    std::size_t max_mesh_triangles = 100000;
    // three.js and its OrbitControls, the text of the files: inlined into the page when there
    // are meshes.
    std::string three_js;
    // The graph around the plan holds at most this many hyperarcs (the plan's own always):
    // every hyperarc of the plan's nodes, then of the nodes one step away, while they fit.
    std::size_t max_graph_hyperarcs = 3000;
};

// What a page holds, for the command's summary line.
struct ReportSummary {
    std::size_t steps = 0;
    std::size_t graph_nodes = 0;
    std::size_t graph_hyperarcs = 0;
    std::size_t mesh_parts = 0;  // 0: no 3D view
    std::size_t triangles = 0;   // in the page, after thinning
    double thinning_cell = 0;    // the clustering grid's cell (0: the meshes as they are)
};

// The HTML page of a repair plan or of a full plan. The schedule and the times are the plan's
// under the `time` reading of DESIGN §9 (seconds), whatever criterion chose it. The graph is
// `feasibility`'s AND/OR graph in assembly mode for a repair (the one `--draw` draws) and in
// the plan's mode for a full plan; building it obeys the feasibility's limits (LimitExceeded).
ReportSummary write_report(std::ostream& out, const Feasibility& feasibility, const RepairPlan& plan,
                           const ReportOptions& options);
ReportSummary write_report(std::ostream& out, const Feasibility& feasibility, const AssemblyPlan& plan,
                           const ReportOptions& options);

}  // namespace aoplan
