#pragma once
// Reading a part's mesh with assimp: OBJ, STL, PLY, OFF, glTF and whatever else assimp reads.
// Polygons are triangulated and node transforms applied, so every mesh of the file lands in
// the file's frame. Points and lines are ignored. An unreadable file, or one without a single
// triangle, throws InputError.

#include <string>
#include <vector>

#include "aoplan/import/triangle_mesh.hpp"

namespace aoplan::import {

[[nodiscard]] TriangleMesh read_mesh(const std::string& path);

// Whether assimp reads files with this name's extension.
[[nodiscard]] bool is_mesh_file(const std::string& path);

// Directories replaced by the mesh files directly in them (sorted by name); files kept in the
// order given. Throws InputError for a missing path or a directory without mesh files.
[[nodiscard]] std::vector<std::string> mesh_files(const std::vector<std::string>& paths);

}  // namespace aoplan::import
