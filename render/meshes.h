// Tessellated unit shapes, uploaded once and scaled per primitive (private).
#pragma once

#include <cstdint>
#include <vector>

namespace naobox::render::internal {

// Interleaved position (3 floats) and normal (3 floats); triangles wind
// counter-clockwise seen from outside.
struct MeshData {
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
};

// Cube of side 1 centred at the origin (flat faces).
MeshData MakeUnitBox();
// Sphere of radius 1 (smooth), `slices` around z and `stacks` pole to pole.
MeshData MakeUnitSphere(int slices, int stacks);
// Cylinder of radius 1 and length 1 along z, centred, with flat caps.
MeshData MakeUnitCylinder(int segments);

}  // namespace naobox::render::internal
