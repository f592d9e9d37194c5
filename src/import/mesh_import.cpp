#include "aoplan/import/mesh_import.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "aoplan/import/direction_set.hpp"
#include "aoplan/import/mesh_reader.hpp"
#include "aoplan/import/surface_distance.hpp"
#include "aoplan/import/sweep_raster.hpp"
#include "aoplan/model/suggest.hpp"
#include "io/json_reader.hpp"

namespace aoplan::import {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Whether the box of a, translated along +d by some t > 0, can meet the box of b (the ray
// from the origin meets the Minkowski difference b - a, grown by `margin`).
bool boxes_can_meet(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b, const Eigen::Vector3d& d, double margin) {
    const Eigen::Vector3d lo = b.min() - a.max() - Eigen::Vector3d::Constant(margin);
    const Eigen::Vector3d hi = b.max() - a.min() + Eigen::Vector3d::Constant(margin);
    double t0 = 0, t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-15) {
            if (lo[k] > 0 || hi[k] < 0) return false;
            continue;
        }
        double ta = lo[k] / d[k], tb = hi[k] / d[k];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

// The direction named by --gravity; throws InputError for a name not in the set.
DirectionIndex gravity_direction(const std::vector<Direction>& directions, const std::string& name) {
    std::string names;
    std::vector<std::string> all;
    for (DirectionIndex d = 0; d < directions.size(); ++d) {
        if (directions[d].name == name) return d;
        names += (names.empty() ? "" : " ") + directions[d].name;
        all.push_back(directions[d].name);
    }
    throw InputError("command line", "--gravity",
                     fmt::format("unknown direction \"{}\"{} (the directions are {})", name, did_you_mean(name, all), names));
}

// Throws InputError unless --fixture names one of the ids, or is "largest".
void check_fixture_name(const std::vector<std::string>& ids, const std::string& name) {
    if (name == "largest" || std::find(ids.begin(), ids.end(), name) != ids.end()) return;
    std::string list;
    for (const std::string& id : ids) list += (list.empty() ? "" : " ") + id;
    std::vector<std::string> names = ids;
    names.emplace_back("largest");
    throw InputError("command line", "--fixture",
                     fmt::format("unknown part \"{}\"{} (the parts are {}, or \"largest\"; a part's id is its mesh file's name "
                                 "without the extension)", name, did_you_mean(name, names), list));
}

// The part named by --fixture: an id, or "largest" (the largest bounding box by volume, the
// first of equals); sets the report's fields for the latter.
PartIndex fixture_part(const Model& m, const std::vector<TriangleMesh>& meshes, const std::string& name, MeshImportReport& report) {
    if (const auto p = m.find_part(name)) return *p;
    PartIndex best = 0;
    double volume = -1;
    for (PartIndex p = 0; p < meshes.size(); ++p) {
        const double v = meshes[p].bounds().volume();
        if (v > volume) best = p, volume = v;
    }
    report.fixture_largest = true;
    report.fixture_volume = volume;
    return best;
}

// Moves the meshes that the pose files name; returns how many. A pose for no part, or two for
// one, is an error.
std::size_t apply_poses(std::vector<PartMesh>& parts, const std::vector<PoseFile>& files) {
    std::map<std::string, std::string> posed;  // part id -> the file that posed it
    for (const PoseFile& f : files)
        for (const auto& [id, pose] : f.poses) {
            // Captured by an init-capture: clang 14 cannot capture a structured binding (P1091).
            const auto part = std::find_if(parts.begin(), parts.end(), [&id = id](const PartMesh& p) { return p.id == id; });
            std::string at = "/";  // not "/" + ...: GCC 12 warns wrongly (-Wrestrict) on that
            at += io::escape_pointer_token(id);
            if (part == parts.end()) {
                std::string list;
                for (const PartMesh& p : parts) list += (list.empty() ? "" : " ") + p.id;
                throw InputError(f.file, at, fmt::format("no mesh gives the part \"{}\" (the parts are {})", id, list));
            }
            if (!posed.emplace(id, f.file).second)
                throw InputError(f.file, at, fmt::format("the part \"{}\" has a pose in {} already", id, posed[id]));
            apply_pose(pose, part->mesh);
        }
    return posed.size();
}

// The part ids: the file names without their extensions, which must be UTF-8 (they become
// JSON strings).
std::vector<std::string> stems(const std::vector<std::string>& files) {
    std::vector<std::string> out;
    for (const std::string& f : files) {
        out.push_back(std::filesystem::path(f).stem().string());
        if (io::invalid_utf8(out.back()) != std::string::npos)
            throw InputError(f, "", "the file name is not UTF-8, and it names the part: rename the file");
    }
    return out;
}

std::vector<std::vector<std::string>> components(const Model& m) {
    const std::size_t n = m.part_count();
    std::vector<std::size_t> root(n);
    for (std::size_t k = 0; k < n; ++k) root[k] = k;
    auto find = [&](std::size_t k) {
        while (root[k] != k) k = root[k] = root[root[k]];
        return k;
    };
    for (const Contact& c : m.contacts) root[find(c.first)] = find(c.second);
    std::map<std::size_t, std::vector<std::string>> groups;
    for (std::size_t k = 0; k < n; ++k) groups[find(k)].push_back(m.parts[k].id);
    std::vector<std::vector<std::string>> out;
    for (auto& [r, ids] : groups) out.push_back(std::move(ids));
    return out;
}

}  // namespace

std::vector<std::string> overlap_warnings(const MeshImportReport& report, std::size_t max_pairs) {
    std::vector<std::string> out;
    const std::size_t n = report.overlaps.size();
    if (n == 0) return out;
    out.push_back(fmt::format("warning: {} of parts {} by more than the tolerance {:.6g} (meshes not in assembled pose, "
                              "or at different scales?); the blocking computed there is not to be trusted:",
                              n == 1 ? std::string("1 pair") : fmt::format("{} pairs", n), n == 1 ? "overlaps" : "overlap",
                              report.tolerance));
    for (std::size_t k = 0; k < std::min(n, max_pairs); ++k) {
        const PartOverlap& o = report.overlaps[k];
        out.push_back(fmt::format("  {} and {} overlap by at least {:.3g}, at ({:.6g}, {:.6g}, {:.6g})", o.first, o.second, o.depth,
                                  o.point[0], o.point[1], o.point[2]));
    }
    if (n > max_pairs) out.push_back(fmt::format("  and {} more {}", n - max_pairs, n - max_pairs == 1 ? "pair" : "pairs"));
    return out;
}

double default_tolerance(double size) { return size > 0 ? 0.002 * size : 1e-6; }

MeshImport import_meshes(std::vector<PartMesh> parts, const MeshImportOptions& options) {
    MeshImport out;
    MeshImportReport& report = out.report;
    Model& model = out.model;
    model.name = options.name;
    model.directions = direction_set(options.directions);
    model.opposite = opposites(model.directions);
    if (parts.empty()) throw InputError("command line", "", "no meshes to import");
    if (options.tolerance && !(*options.tolerance > 0))
        throw InputError("command line", "--tolerance", fmt::format("the tolerance must be positive, not {}", *options.tolerance));

    const Clock::time_point contacts_start = Clock::now();
    std::set<std::string> ids;
    for (PartMesh& p : parts) {
        if (p.id.empty()) throw InputError(p.file, "", "a part needs a non-empty id (the file name)");
        if (!ids.insert(p.id).second)
            throw InputError(p.file, "", fmt::format("two meshes give the part id \"{}\": ids come from file names without the extension", p.id));
    }
    report.posed_parts = apply_poses(parts, options.poses);
    Eigen::AlignedBox3d all;
    for (const PartMesh& p : parts) all.extend(p.mesh.bounds());
    report.parts = parts.size();
    report.size = all.isEmpty() ? 0.0 : all.diagonal().norm();
    const double min_area = 1e-14 * report.size * report.size;
    std::vector<TriangleMesh> meshes;
    meshes.reserve(parts.size());
    for (PartMesh& p : parts) {
        report.degenerate_triangles += remove_degenerate_triangles(p.mesh, min_area);
        if (p.mesh.triangles.empty())
            throw InputError(p.file.empty() ? p.id : p.file, "", "the mesh has no triangles with area (all are degenerate)");
        report.triangles += p.mesh.triangle_count();
        Part part;
        part.id = p.id;
        part.name = p.id;
        part.mesh = p.file;
        model.parts.push_back(std::move(part));
        meshes.push_back(std::move(p.mesh));
    }
    if (!options.gravity.empty()) model.gravity = gravity_direction(model.directions, options.gravity);
    if (!options.fixture.empty()) {
        std::vector<std::string> all_ids;
        for (const Part& p : model.parts) all_ids.push_back(p.id);
        check_fixture_name(all_ids, options.fixture);
        model.fixture = fixture_part(model, meshes, options.fixture, report);
    }
    report.tolerance_chosen = !options.tolerance;
    report.tolerance = options.tolerance ? *options.tolerance : default_tolerance(report.size);
    // Coordinates in doubles resolve about 1e-16 of the size; contacts and sweeps need room
    // above that. Below a billionth of the size a tolerance means nothing, and its rasters
    // would only grow coarser again at great cost.
    if (report.size > 0 && report.tolerance < min_relative_tolerance * report.size)
        throw InputError("command line", "--tolerance",
                         fmt::format("the tolerance {:.6g} is below a billionth of the model's size ({:.6g}, the diagonal of "
                                     "its bounding box): give {:.3g} or more (the default is {:.6g})",
                                     report.tolerance, report.size, min_relative_tolerance * report.size,
                                     default_tolerance(report.size)));
    const double tol = report.tolerance;

    const std::size_t n = meshes.size();
    std::vector<char> touching(n * n, 0);
    for (const SurfaceProximity& p : near_pairs(meshes, tol)) touching[p.first * n + p.second] = 1;
    for (const SurfaceOverlap& o : deep_overlaps(meshes, tol))
        report.overlaps.push_back({model.parts[o.first].id, model.parts[o.second].id, o.depth, {o.point.x(), o.point.y(), o.point.z()}});
    report.contact_seconds = seconds_since(contacts_start);

    // blocked[d][i * n + j]: i translated along d collides with j.
    const Clock::time_point blocking_start = Clock::now();
    std::vector<Eigen::AlignedBox3d> boxes;
    for (const TriangleMesh& m : meshes) boxes.push_back(m.bounds());
    const std::size_t nd = model.directions.size();
    std::vector<std::vector<char>> blocked(nd, std::vector<char>(n * n, 0));
    std::vector<char> done(nd, 0);
    SweepSettings settings{tol, options.max_rays};
    for (DirectionIndex d = 0; d < nd; ++d) {
        if (done[d]) continue;
        const DirectionIndex back = model.opposite[d];
        done[d] = done[back] = 1;
        const auto& dv = model.directions[d].vector;
        const Eigen::Vector3d dir(dv[0], dv[1], dv[2]);
        const SweepRaster raster(meshes, dir);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) {
                const bool ahead = boxes_can_meet(boxes[i], boxes[j], dir, tol);
                const bool behind = boxes_can_meet(boxes[i], boxes[j], -dir, tol);
                if (!ahead && !behind) continue;
                ++report.pair_tests;
                const SweepVerdict v = raster.test(i, j, settings);
                blocked[d][i * n + j] = v.forward;
                blocked[back][i * n + j] = v.backward;
            }
    }
    for (PartIndex i = 0; i < n; ++i)
        for (PartIndex j = i + 1; j < n; ++j) {
            std::vector<DirectionIndex> free, stuck;
            for (DirectionIndex d = 0; d < nd; ++d) (blocked[d][i * n + j] ? stuck : free).push_back(d);
            if (touching[i * n + j]) model.contacts.push_back({i, j, free});
            else if (!stuck.empty()) model.blocking.push_back({i, j, stuck});
        }
    report.blocking_seconds = seconds_since(blocking_start);
    report.contacts = model.contacts.size();
    report.blocking_entries = model.blocking.size();
    report.components = components(model);
    return out;
}

MeshImport import_mesh_files(const std::vector<std::string>& files, const MeshImportOptions& options) {
    // The set-up's names are checked before the files are read: a typo fails at once.
    if (!options.gravity.empty()) (void)gravity_direction(direction_set(options.directions), options.gravity);
    if (!options.fixture.empty()) check_fixture_name(stems(files), options.fixture);
    const Clock::time_point start = Clock::now();
    const std::vector<std::string> ids = stems(files);
    std::vector<PartMesh> parts;
    for (std::size_t k = 0; k < files.size(); ++k) parts.push_back({ids[k], files[k], read_mesh(files[k])});
    const double read = seconds_since(start);
    MeshImport out = import_meshes(std::move(parts), options);
    out.report.read_seconds = read;
    return out;
}

}  // namespace aoplan::import
