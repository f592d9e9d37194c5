#include "import_commands.hpp"

#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "aoplan/import/csv_matrix.hpp"
#include "aoplan/import/interference_matrices.hpp"
#include "aoplan/import/mesh_import.hpp"
#include "aoplan/import/mesh_reader.hpp"
#include "aoplan/import/model_writer.hpp"
#include "aoplan/import/pose_file.hpp"
#include "aoplan/io/model_loader.hpp"
#include "output_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aoplan;
using namespace aoplan::import;

bool to_stdout(const std::string& path) { return path == "-"; }

// Writes the model, after checking that it loads back (it always should: a failure is a bug,
// reported as such rather than leaving a file that `aoplan check` refuses).
void write_model(const Model& model, const std::string& path, const std::vector<std::string>& inputs) {
    const std::string text = model_text(model);
    (void)parse_model(text, path);
    cli::OutputFile out(path, inputs);
    out.stream() << text;
    out.commit();
}

// Summaries go to standard output, or to standard error when the model does.
std::ostream& summary_stream(const std::string& output) { return to_stdout(output) ? std::cerr : std::cout; }

int run_import_matrices(const ImportOptions& o) {
    MatrixSources s;
    s.liaisons = read_csv_matrix(o.liaisons);
    for (std::size_t a = 0; a < 3; ++a)
        if (!o.axes[a].empty()) s.axes[a] = read_csv_matrix(o.axes[a]);
    if (!o.names.empty()) {
        s.names = read_names(o.names);
        s.names_file = o.names;
    }
    s.convention = o.convention == "free" ? MatrixConvention::free : MatrixConvention::blocked;
    Model model = model_from_matrices(s);
    model.name = o.name;
    write_model(model, o.output, {o.liaisons, o.axes[0], o.axes[1], o.axes[2], o.names});
    std::string directions;
    for (const Direction& d : model.directions) directions += (directions.empty() ? "" : " ") + d.name;
    summary_stream(o.output) << fmt::format("{}: {} parts, {} contacts, {} blocking entries; directions {}\n",
                                            to_stdout(o.output) ? "model" : o.output, model.part_count(),
                                            model.contacts.size(), model.blocking.size(), directions);
    return 0;
}

int run_import_meshes(const ImportOptions& o) {
    MeshImportOptions options;
    if (o.tolerance != 0) options.tolerance = o.tolerance;
    options.directions = o.directions;
    options.gravity = o.gravity;
    options.fixture = o.fixture;
    options.poses = directory_pose_files(o.meshes);
    const std::vector<std::string> files = mesh_files(o.meshes);
    options.name = o.name.empty() ? fs::path(files.front()).parent_path().filename().string() : o.name;
    MeshImport result = import_mesh_files(files, options);
    // Mesh paths relative to the model file, so that the two can move together.
    if (!to_stdout(o.output)) {
        const fs::path base = fs::absolute(fs::path(o.output)).parent_path();
        for (Part& p : result.model.parts) {
            std::error_code ec;
            const fs::path rel = fs::relative(fs::absolute(p.mesh), base, ec);
            if (!ec && !rel.empty()) p.mesh = rel.generic_string();
        }
    }
    write_model(result.model, o.output, files);
    const MeshImportReport& r = result.report;
    std::ostream& out = summary_stream(o.output);
    out << fmt::format("{}: {} parts, {} triangles", to_stdout(o.output) ? "model" : o.output, r.parts, r.triangles);
    if (r.degenerate_triangles > 0) out << fmt::format(" ({} degenerate dropped)", r.degenerate_triangles);
    out << fmt::format("\n  size {:.6g} (bounding-box diagonal); tolerance {:.6g}{}\n", r.size, r.tolerance,
                       r.tolerance_chosen ? " (chosen: 0.2% of the size; set it with --tolerance)" : "");
    out << fmt::format("  {} contacts, {} blocking entries, {} directions\n", r.contacts, r.blocking_entries,
                       result.model.directions.size());
    if (!options.poses.empty()) {
        std::string files;
        for (const PoseFile& f : options.poses) files += (files.empty() ? "" : ", ") + f.file;
        out << fmt::format("  poses of {} {} from {}\n", r.posed_parts, r.posed_parts == 1 ? "part" : "parts", files);
    }
    const Model& m = result.model;
    if (m.gravity || m.fixture) {
        std::string setup;
        if (m.gravity) setup = "gravity " + m.directions[*m.gravity].name;
        if (m.fixture) {
            setup += (setup.empty() ? "" : "; ") + fmt::format("fixture {}", m.parts[*m.fixture].id);
            if (r.fixture_largest) setup += fmt::format(" (the largest bounding box: volume {:.6g})", r.fixture_volume);
        }
        out << "  " << setup << "\n";
    }
    if (r.components.size() > 1) {
        out << fmt::format("  warning: the contact graph has {} components:", r.components.size());
        for (const auto& c : r.components) {
            std::string ids;
            for (const auto& id : c) ids += (ids.empty() ? "" : " ") + id;
            out << " {" << ids << "}";
        }
        out << " (a larger --tolerance may join them)\n";
    }
    out << fmt::format("  time {:.3f} s: reading {:.3f} s, contacts {:.3f} s, blocking {:.3f} s ({} pair sweeps)\n",
                       r.total_seconds(), r.read_seconds, r.contact_seconds, r.blocking_seconds, r.pair_tests);
    // Warnings go to standard error, after the summary: the model is written all the same.
    out.flush();
    for (const std::string& line : overlap_warnings(r)) std::cerr << line << "\n";
    return 0;
}

}  // namespace

// The meshes as import-meshes read them: a config.json beside a mesh poses it.
ReportMeshReader report_mesh_reader(char** /*argv*/) {
    return [](const Model& model, const std::string& model_file) {
        std::vector<ReportMesh> out;
        for (const Part& p : model.parts)
            if (p.mesh.empty()) return std::vector<ReportMesh>{};
        const fs::path base = model_file == "-" ? fs::path() : fs::path(model_file).parent_path();
        std::map<std::string, PoseFile> poses;  // by directory
        for (const Part& p : model.parts) {
            const fs::path file = fs::path(p.mesh).is_absolute() ? fs::path(p.mesh) : base / p.mesh;
            TriangleMesh mesh = read_mesh(file.string());
            const std::string dir = file.parent_path().string();
            if (!poses.count(dir)) {
                std::vector<PoseFile> found = directory_pose_files({dir.empty() ? std::string(".") : dir});
                poses[dir] = found.empty() ? PoseFile{} : found.front();
            }
            const auto pose = poses[dir].poses.find(file.stem().string());
            if (pose != poses[dir].poses.end()) apply_pose(pose->second, mesh);
            ReportMesh m;
            for (const Eigen::Vector3d& v : mesh.vertices)
                for (int k = 0; k < 3; ++k) m.positions.push_back(static_cast<float>(v[k]));
            for (const auto& t : mesh.triangles) m.triangles.insert(m.triangles.end(), t.begin(), t.end());
            out.push_back(std::move(m));
        }
        return out;
    };
}

// aoplan-import: the commands themselves.
std::function<int()> add_import_commands(CLI::App& app, char** /*argv*/) {
    const ImportCommands c = add_import_options(app);
    return [c]() -> int {
        if (*c.matrices) return run_import_matrices(*c.options);
        if (*c.meshes) return run_import_meshes(*c.options);
        return -1;
    };
}
