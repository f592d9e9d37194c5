// Import time per assembly and per triangle (docs/PERFORMANCE.md).
//
//   import_bench                       every IKEA piece in ../shared/data/ikea, and synthetic
//                                      stacks of finely tessellated boxes up to ~1.6M triangles
//   import_bench --benchmark_filter=Ikea
//
// Each IKEA benchmark reads the meshes once, then imports them (contacts and blocking along
// the six axes) per iteration; items/s is triangles per second.

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "aoplan/import/mesh_import.hpp"
#include "aoplan/import/mesh_reader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aoplan::import;

std::vector<PartMesh> read_piece(const std::string& dir) {
    std::vector<PartMesh> parts;
    for (const std::string& f : mesh_files({dir})) parts.push_back({fs::path(f).stem().string(), f, read_mesh(f)});
    return parts;
}

void import_parts(benchmark::State& state, const std::vector<PartMesh>& parts, int directions) {
    std::size_t triangles = 0;
    for (const PartMesh& p : parts) triangles += p.mesh.triangle_count();
    MeshImportOptions options;
    options.directions = directions;
    MeshImportReport report;
    for (auto _ : state) {
        MeshImport r = import_meshes(parts, options);
        report = r.report;
        benchmark::DoNotOptimize(r.model);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * triangles));
    state.counters["parts"] = static_cast<double>(parts.size());
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["contacts"] = static_cast<double>(report.contacts);
    // Seconds per triangle (shown with an SI prefix: 12u is 12 microseconds).
    state.counters["per_triangle"] = benchmark::Counter(static_cast<double>(triangles),
                                                        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// A box whose faces are k x k grids of squares: 12 k^2 triangles.
TriangleMesh tessellated_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::size_t k) {
    TriangleMesh m;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int a = (axis + 1) % 3, b = (axis + 2) % 3;
            const auto base = static_cast<std::uint32_t>(m.vertices.size());
            for (std::size_t i = 0; i <= k; ++i)
                for (std::size_t j = 0; j <= k; ++j) {
                    Eigen::Vector3d p;
                    p[axis] = side ? hi[axis] : lo[axis];
                    p[a] = lo[a] + (hi[a] - lo[a]) * static_cast<double>(i) / static_cast<double>(k);
                    p[b] = lo[b] + (hi[b] - lo[b]) * static_cast<double>(j) / static_cast<double>(k);
                    m.vertices.push_back(p);
                }
            auto at = [&](std::size_t i, std::size_t j) { return base + static_cast<std::uint32_t>(i * (k + 1) + j); };
            for (std::size_t i = 0; i < k; ++i)
                for (std::size_t j = 0; j < k; ++j) {
                    m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
                    m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
                }
        }
    return m;
}

// Four boxes stacked in z, each with 12 k^2 triangles.
void BM_TessellatedStack(benchmark::State& state) {
    const auto k = static_cast<std::size_t>(state.range(0));
    std::vector<PartMesh> parts;
    for (int z = 0; z < 4; ++z)
        parts.push_back({"box" + std::to_string(z), "", tessellated_box(Eigen::Vector3d(0, 0, z), Eigen::Vector3d(1, 1, z + 1), k)});
    import_parts(state, parts, 6);
}
BENCHMARK(BM_TessellatedStack)->Arg(10)->Arg(40)->Arg(100)->Arg(180)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    std::vector<fs::path> pieces;
    std::error_code ec;
    if (fs::is_directory(AOPLAN_IKEA_DIR, ec))
        for (const auto& category : fs::directory_iterator(AOPLAN_IKEA_DIR))
            if (category.is_directory())
                for (const auto& piece : fs::directory_iterator(category.path()))
                    if (piece.is_directory()) pieces.push_back(piece.path());
    std::sort(pieces.begin(), pieces.end());
    for (const fs::path& p : pieces) {
        const std::string name = p.parent_path().filename().string() + "/" + p.filename().string();
        auto parts = std::make_shared<std::vector<PartMesh>>(read_piece(p.string()));
        benchmark::RegisterBenchmark(("Ikea/" + name).c_str(), [parts](benchmark::State& s) { import_parts(s, *parts, 6); })
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("Ikea26/" + name).c_str(), [parts](benchmark::State& s) { import_parts(s, *parts, 26); })
            ->Unit(benchmark::kMillisecond);
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
