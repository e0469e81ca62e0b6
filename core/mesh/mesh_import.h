#pragma once
/// @file Mesh import through assimp: STL (ASCII and binary), OBJ, PLY, OFF and every other
/// format assimp reads. All meshes of the scene are flattened with their node transforms.

#include "core/mesh/mesh.h"
#include "core/util/expected.h"

#include <string>

namespace sp::mesh {

struct ImportOptions {
    double scale = 1.0; ///< model units → mm
    bool yUp = false;   ///< the model is Y-up (OBJ, glTF habit): turn it Z-up, (x, y, z) → (x, −z, y)
};

/// True when `path`'s extension is one assimp imports and not a G-code extension.
bool isMeshFile(const std::string& path);

/// Reads the model. Errors: InputMissing (no such file), BadInput (assimp's message, or a
/// model without a single usable triangle), InvalidOptions (scale not positive).
util::Expected<TriangleMesh> importMesh(const std::string& path, const ImportOptions& options);

/// The same filter the importer applies, for meshes built in code (tests, generators).
TriangleMesh makeMesh(std::vector<Triangle> triangles);

} // namespace sp::mesh
