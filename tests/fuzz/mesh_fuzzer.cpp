// The mesh reader. read_mesh runs assimp in a forked child (src/import/mesh_reader.cpp), so a
// crash in assimp is already an InputError; what runs in aoplan's own process is the PLY
// header check and the decoding of the child's reply, and those are fuzzed here on the bytes
// directly (src/import/mesh_reader_detail.hpp): every input is tried as a PLY file's header and
// as a reply. assimp itself is not instrumented (a Debian library) and the child's coverage
// never reaches libFuzzer, so fuzzing through the child would be blind and a fork per input;
// with AOPLAN_FUZZ_MESH_CHILD=1 in the environment each input is also written to a temporary
// file and read whole with read_mesh, child and all (the regression corpus replays this way in
// ctest, so the crash inputs of ../shared/fuzz-inputs stay covered end to end).

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "aoplan/import/mesh_reader.hpp"
#include "fuzz_support.hpp"
#include "import/mesh_reader_detail.hpp"

namespace {

namespace fs = std::filesystem;

// The invariant every consumer of a mesh relies on (TriangleMesh::corner indexes vertices).
void check_mesh(const aoplan::import::TriangleMesh& mesh) {
    for (const auto& t : mesh.triangles)
        for (const std::uint32_t v : t)
            if (v >= mesh.vertices.size()) std::abort();
    aoplan::import::TriangleMesh copy = mesh;
    (void)copy.bounds();
    (void)aoplan::import::remove_degenerate_triangles(copy, 0.0);
}

// A file of the input's bytes under the temporary directory, removed on destruction. The
// extension follows the content, since assimp picks its reader by the extension first.
class TemporaryMesh {
public:
    explicit TemporaryMesh(const std::string& bytes) {
        const std::string ext = bytes.rfind("ply", 0) == 0     ? ".ply"
                                : bytes.rfind("solid", 0) == 0 ? ".stl"
                                : bytes.rfind("OFF", 0) == 0   ? ".off"
                                                               : ".obj";
        path_ = (fs::temp_directory_path() / ("aoplan-mesh-fuzz-" + std::to_string(::getpid()) + ext)).string();
        std::ofstream(path_, std::ios::binary) << bytes;
    }
    ~TemporaryMesh() {
        std::error_code ec;
        fs::remove(path_, ec);
    }
    TemporaryMesh(const TemporaryMesh&) = delete;
    TemporaryMesh& operator=(const TemporaryMesh&) = delete;
    [[nodiscard]] const std::string& path() const { return path_; }

private:
    std::string path_;
};

bool through_child() {
    const char* flag = std::getenv("AOPLAN_FUZZ_MESH_CHILD");
    return flag && std::string(flag) == "1";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes = aoplan::fuzz::text_of(data, size);
    aoplan::fuzz::expect_input_errors([&] {
        std::istringstream header(bytes);
        aoplan::import::detail::check_ply_header(header, bytes.size(), "fuzz.ply");
    });
    aoplan::fuzz::expect_input_errors([&] { check_mesh(aoplan::import::detail::mesh_from_reply(bytes, "fuzz.ply")); });
    if (through_child()) {
        const TemporaryMesh file(bytes);
        aoplan::fuzz::expect_input_errors([&] { check_mesh(aoplan::import::read_mesh(file.path())); });
    }
    return 0;
}
