#include "aoplan/import/mesh_reader.hpp"

#include <algorithm>
#include <filesystem>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include "aoplan/errors.hpp"

namespace aoplan::import {

namespace fs = std::filesystem;

TriangleMesh read_mesh(const std::string& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw InputError(path, "", "no such mesh file");
    Assimp::Importer importer;
    // Points and lines are dropped; only triangles matter.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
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
