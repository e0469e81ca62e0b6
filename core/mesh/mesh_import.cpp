#include "core/mesh/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace sp::mesh {

namespace {

std::string lowerExtension(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

bool isDegenerate(const Triangle& t)
{
    double longest2 = 0.0;
    for (int i = 0; i < 3; ++i)
        longest2 = std::max(longest2, (t.v[(i + 1) % 3] - t.v[i]).squaredNorm());
    const double a = doubleArea(t);
    return !(longest2 > 0.0) || !(a > kDegenerateRelArea * longest2) || !std::isfinite(a);
}

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             const ImportOptions& options, std::vector<Triangle>& out, MeshStats& stats)
{
    const aiMatrix4x4 transform = parent * node.mTransformation;
    for (unsigned m = 0; m < node.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
        ++stats.meshes;
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) {
                ++stats.nonTriangleFaces;
                continue;
            }
            Triangle t;
            for (int k = 0; k < 3; ++k) {
                const aiVector3D p = transform * mesh.mVertices[face.mIndices[k]];
                const Vec3 q(p.x, p.y, p.z);
                t.v[k] = options.yUp ? Vec3(q.x(), -q.z(), q.y()) : q;
                t.v[k] *= options.scale;
            }
            out.push_back(t);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c)
        collect(scene, *node.mChildren[c], transform, options, out, stats);
}

} // namespace

bool isMeshFile(const std::string& path)
{
    const std::string ext = lowerExtension(path);
    static const char* const kGcode[] = {".ngc", ".nc", ".gcode", ".tap", ".cnc", ".g", ".txt", ".iso"};
    for (const char* g : kGcode)
        if (ext == g)
            return false;
    if (ext.empty())
        return false;
    Assimp::Importer importer;
    return importer.IsExtensionSupported(ext.c_str());
}

TriangleMesh makeMesh(std::vector<Triangle> triangles)
{
    TriangleMesh mesh;
    mesh.triangles.reserve(triangles.size());
    for (const Triangle& t : triangles) {
        if (isDegenerate(t)) {
            ++mesh.stats.degenerateSkipped;
            continue;
        }
        mesh.triangles.push_back(t);
        for (const Vec3& v : t.v)
            mesh.stats.bounds.add(v);
    }
    mesh.stats.triangles = mesh.triangles.size();
    return mesh;
}

util::Expected<TriangleMesh> importMesh(const std::string& path, const ImportOptions& options)
{
    using util::ErrorCode;
    if (!(options.scale > 0.0) || !std::isfinite(options.scale))
        return util::makeError(ErrorCode::InvalidOptions, "mesh scale must be a positive number");
    {
        std::ifstream probe(path, std::ios::binary);
        if (!probe)
            return util::makeError(ErrorCode::InputMissing, path + ": cannot open the file");
    }
    Assimp::Importer importer;
    // Triangulate polygons; keep everything else as written (degenerate and duplicate
    // triangles are counted and handled here, not silently removed by assimp).
    const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
    if (scene == nullptr || scene->mRootNode == nullptr) {
        std::string why = importer.GetErrorString();
        if (why.empty())
            why = "not a mesh assimp can read";
        util::Diagnostic d;
        d.file = path;
        d.message = why;
        return util::makeError(ErrorCode::BadInput, path + ": " + why, {d});
    }
    std::vector<Triangle> triangles;
    MeshStats stats;
    collect(*scene, *scene->mRootNode, aiMatrix4x4(), options, triangles, stats);
    TriangleMesh mesh = makeMesh(std::move(triangles));
    mesh.stats.meshes = stats.meshes;
    mesh.stats.nonTriangleFaces = stats.nonTriangleFaces;
    if (mesh.triangles.empty()) {
        util::Diagnostic d;
        d.file = path;
        d.message = "the model holds no usable triangle";
        return util::makeError(ErrorCode::BadInput, path + ": the model holds no usable triangle", {d});
    }
    return mesh;
}

} // namespace sp::mesh
