#pragma once
// Making the parts' meshes small enough for a report that is mailed: vertex clustering (the
// vertices in one cell of a grid become one, triangles that collapse are dropped), with the
// grid made coarser until the meshes fit a triangle budget.

#include <cstddef>
#include <vector>

#include "aoplan/report/report_writer.hpp"

namespace aoplan {

// The meshes as they are when they hold at most `max_triangles` triangles in all; else each
// clustered on one grid over all of them (so parts that touch keep touching), the finest of
// cell sizes halving from the whole box that fits. Returns the cell size used (0: untouched).
double thin_meshes(std::vector<ReportMesh>& meshes, std::size_t max_triangles);

// Clusters one mesh on a grid of cells of `cell` (> 0) anchored at `origin`.
[[nodiscard]] ReportMesh cluster_vertices(const ReportMesh& mesh, const float origin[3], double cell);

}  // namespace aoplan
