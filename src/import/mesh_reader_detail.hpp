#pragma once
// The parts of read_mesh that run in aoplan's own process, on bytes rather than a file, so
// that the fuzz harness of the mesh reader (tests/fuzz/mesh_fuzzer.cpp) reaches them without a
// file or a child process. Private to the library.

#include <cstdint>
#include <istream>
#include <string>

#include "aoplan/import/triangle_mesh.hpp"

namespace aoplan::import::detail {

// PLY headers longer than this are refused (real ones are a dozen lines and a few comments).
inline constexpr int max_ply_header_lines = 1000;

// The PLY header (read from `in`), before assimp sees the file: it must end (an end_header
// line), and it declares how many vertices and faces follow; each takes at least one byte, so
// a header that declares more than the file's `size` bytes is refused before assimp allocates
// for them. Either is an InputError naming `path`.
void check_ply_header(std::istream& in, std::uintmax_t size, const std::string& path);

// The mesh from the reading child's reply: a byte 1 and the vertices and triangles, or a byte
// 0 and the message of the child's input error (rethrown here). A short or inconsistent reply
// (the child died half-way) throws InputError too.
[[nodiscard]] TriangleMesh mesh_from_reply(const std::string& bytes, const std::string& path);

}  // namespace aoplan::import::detail
