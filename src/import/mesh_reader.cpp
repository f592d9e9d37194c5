#include "aoplan/import/mesh_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "import/mesh_reader_detail.hpp"

namespace aoplan::import {

namespace fs = std::filesystem;

namespace {

// The reading itself, with assimp, in the process that calls it.
TriangleMesh read_with_assimp(const std::string& path) {
    Assimp::Importer importer;
    // Points and lines are dropped; only triangles matter.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                       aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || !scene->mRootNode) {
        const std::string why = importer.GetErrorString();
        throw InputError(path, "", "cannot read the mesh" + (why.empty() ? std::string() : ": " + why));
    }
    TriangleMesh out;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* mesh = scene->mMeshes[m];
        const auto base = static_cast<std::uint32_t>(out.vertices.size());
        for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D& p = mesh->mVertices[v];
            out.vertices.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;
            out.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
        }
    }
    for (const auto& v : out.vertices)
        if (!v.allFinite()) throw InputError(path, "", "the mesh has a vertex that is not a finite number");
    if (out.triangles.empty()) throw InputError(path, "", "the mesh has no triangles");
    return out;
}

void write_all(int fd, const void* data, std::size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w <= 0) ::_exit(3);
        p += w;
        n -= static_cast<std::size_t>(w);
    }
}

template <class T>
T take(const std::string& bytes, std::size_t& at) {
    T v{};
    if (at + sizeof(T) > bytes.size()) throw std::length_error("short");
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
}

}  // namespace

namespace detail {

void check_ply_header(std::istream& in, std::uintmax_t size, const std::string& path) {
    std::string line;
    std::uintmax_t declared = 0;
    bool ended = false;
    for (int lines = 0; lines < max_ply_header_lines && std::getline(in, line); ++lines) {
        // The word alone on its line ("end_headerX" is no end for assimp either).
        if (line.rfind("end_header", 0) == 0 && line.find_first_not_of(" \t\r", 10) == std::string::npos) {
            ended = true;
            break;
        }
        std::istringstream words(line);
        std::string element, name;
        std::uintmax_t count = 0;
        // Saturating: two counts near 2^64 must not wrap around to a small total.
        if (words >> element >> name >> count && element == "element")
            declared = count > UINTMAX_MAX - declared ? UINTMAX_MAX : declared + count;
    }
    // assimp's PLY reader loops without end on a header that never ends (found by fuzzing: 28
    // bytes, or an "end_headerend_header" line, kept the child busy until its 120 s alarm).
    if (!ended)
        throw InputError(path, "header", fmt::format("no end_header line in the first {} lines: not a PLY file", max_ply_header_lines));
    if (declared > size)
        throw InputError(path, "", fmt::format("the PLY header declares {} elements, more than the file's {} bytes hold", declared, size));
}

TriangleMesh mesh_from_reply(const std::string& bytes, const std::string& path) {
    if (bytes.empty()) throw InputError(path, "", "the mesh library failed reading this file: it is malformed");
    if (bytes[0] == 0) {
        // The child's InputError, whole: "FILE: PLACE: what", rebuilt with this file.
        std::string what = bytes.substr(1);
        const std::string prefix = path + ": ";
        if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
        throw InputError(path, "", what);
    }
    if (bytes[0] != 1) throw InputError(path, "", "the mesh reader sent a reply that is neither a mesh nor an error");
    TriangleMesh out;
    try {
        std::size_t at = 1;
        const auto nv = take<std::uint64_t>(bytes, at);
        if (nv > bytes.size() / 24) throw std::length_error("short");
        out.vertices.reserve(nv);
        for (std::uint64_t k = 0; k < nv; ++k) {
            const double x = take<double>(bytes, at), y = take<double>(bytes, at), z = take<double>(bytes, at);
            out.vertices.emplace_back(x, y, z);
        }
        const auto nt = take<std::uint64_t>(bytes, at);
        if (nt > bytes.size() / 12) throw std::length_error("short");
        out.triangles.reserve(nt);
        for (std::uint64_t k = 0; k < nt; ++k) {
            const auto a = take<std::uint32_t>(bytes, at), b = take<std::uint32_t>(bytes, at), c = take<std::uint32_t>(bytes, at);
            out.triangles.push_back({a, b, c});
        }
    } catch (const std::length_error&) {
        throw InputError(path, "", "the mesh reader stopped half-way");
    }
    // The child's assimp validates the indices, but every user of the mesh indexes its vertices
    // with them unchecked: a reply that is not what the child meant to send must stop here.
    for (std::size_t k = 0; k < out.triangles.size(); ++k)
        for (const std::uint32_t v : out.triangles[k])
            if (v >= out.vertices.size())
                throw InputError(path, "", fmt::format("the mesh reader sent triangle {} with vertex {}, but only {} vertices", k + 1,
                                                       v, out.vertices.size()));
    return out;
}

}  // namespace detail

// assimp is not safe on hostile files (a 28-byte PLY crashes its reader, another trips an
// assertion), so the file is read in a child process: a crash there is an input error here.
// The child sends the mesh back through a pipe: a byte 1 and the vertices and triangles, or a
// byte 0 and the message of the input error.
TriangleMesh read_mesh(const std::string& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw InputError(path, "", "no such mesh file");
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".ply") {
        std::ifstream header(path, std::ios::binary);
        const std::uintmax_t size = fs::file_size(path, ec);
        if (!ec) detail::check_ply_header(header, size, path);
    }
    int fds[2];
    if (::pipe(fds) != 0) throw InputError(path, "", "cannot start reading the mesh (no pipe)");
    std::fflush(nullptr);
    const pid_t child = ::fork();
    if (child < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw InputError(path, "", "cannot start reading the mesh (no process)");
    }
    if (child == 0) {
        ::close(fds[0]);
        ::alarm(120);  // a reader that hangs is stopped as one that crashed
        try {
            const TriangleMesh m = read_with_assimp(path);
            const std::uint8_t ok = 1;
            const std::uint64_t nv = m.vertices.size(), nt = m.triangles.size();
            write_all(fds[1], &ok, 1);
            write_all(fds[1], &nv, sizeof nv);
            for (const auto& v : m.vertices) {
                const double xyz[3] = {v.x(), v.y(), v.z()};
                write_all(fds[1], xyz, sizeof xyz);
            }
            write_all(fds[1], &nt, sizeof nt);
            for (const auto& t : m.triangles) write_all(fds[1], t.data(), sizeof(std::uint32_t) * 3);
        } catch (const std::exception& e) {
            const InputError* input = dynamic_cast<const InputError*>(&e);
            const std::string why = input ? e.what() : path + ": cannot read the mesh: " + e.what();
            const std::uint8_t bad = 0;
            write_all(fds[1], &bad, 1);
            write_all(fds[1], why.data(), why.size());
        } catch (...) {
            ::_exit(4);
        }
        ::close(fds[1]);
        ::_exit(0);
    }
    ::close(fds[1]);
    std::string bytes;
    char buffer[1 << 16];
    for (;;) {
        const ssize_t r = ::read(fds[0], buffer, sizeof buffer);
        if (r > 0) bytes.append(buffer, static_cast<std::size_t>(r));
        else if (r == 0 || errno != EINTR) break;
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes.empty())
        throw InputError(path, "", WIFSIGNALED(status)
                                       ? fmt::format("the mesh library crashed reading this file (signal {}): it is malformed",
                                                     WTERMSIG(status))
                                       : std::string("the mesh library failed reading this file: it is malformed"));
    return detail::mesh_from_reply(bytes, path);
}

bool is_mesh_file(const std::string& path) {
    const std::string ext = fs::path(path).extension().string();
    if (ext.size() < 2) return false;
    Assimp::Importer importer;
    return importer.IsExtensionSupported(ext);
}

std::vector<std::string> mesh_files(const std::vector<std::string>& paths) {
    std::vector<std::string> out;
    for (const std::string& p : paths) {
        std::error_code ec;
        if (fs::is_directory(p, ec)) {
            std::vector<std::string> found;
            for (const auto& entry : fs::directory_iterator(p))
                if (entry.is_regular_file() && is_mesh_file(entry.path().string())) found.push_back(entry.path().string());
            if (found.empty()) throw InputError(p, "", "no mesh files in the directory");
            std::sort(found.begin(), found.end());
            out.insert(out.end(), found.begin(), found.end());
        } else if (fs::exists(p, ec)) {
            out.push_back(p);
        } else {
            throw InputError(p, "", "no such file or directory");
        }
    }
    return out;
}

}  // namespace aoplan::import
