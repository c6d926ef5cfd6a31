#include "meshes.h"

#include <cmath>

namespace naobox::render::internal {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint32_t AddVertex(MeshData* mesh, double px, double py, double pz, double nx, double ny,
                        double nz) {
  const auto index = static_cast<std::uint32_t>(mesh->vertices.size() / 6);
  for (double v : {px, py, pz, nx, ny, nz}) mesh->vertices.push_back(static_cast<float>(v));
  return index;
}

void AddTriangle(MeshData* mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh->indices.insert(mesh->indices.end(), {a, b, c});
}

}  // namespace

MeshData MakeUnitBox() {
  MeshData mesh;
  // For each face: its normal axis and sign; corners walk counter-clockwise
  // seen from outside.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {1, -1}) {
      const int u = (axis + 1) % 3;
      const int v = (axis + 2) % 3;
      double n[3] = {0, 0, 0};
      n[axis] = sign;
      std::uint32_t corner[4];
      const double su[4] = {-0.5, 0.5, 0.5, -0.5};
      const double sv[4] = {-0.5, -0.5, 0.5, 0.5};
      for (int k = 0; k < 4; ++k) {
        double p[3];
        p[axis] = 0.5 * sign;
        // Mirror one tangent on the negative face so the winding stays outward.
        p[u] = su[k] * sign;
        p[v] = sv[k];
        corner[k] = AddVertex(&mesh, p[0], p[1], p[2], n[0], n[1], n[2]);
      }
      AddTriangle(&mesh, corner[0], corner[1], corner[2]);
      AddTriangle(&mesh, corner[0], corner[2], corner[3]);
    }
  }
  return mesh;
}

MeshData MakeUnitSphere(int slices, int stacks) {
  MeshData mesh;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = kPi * i / stacks;  // from +z down
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * kPi * j / slices;
      const double x = std::sin(theta) * std::cos(phi);
      const double y = std::sin(theta) * std::sin(phi);
      const double z = std::cos(theta);
      AddVertex(&mesh, x, y, z, x, y, z);
    }
  }
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(j);
      const std::uint32_t b = a + row;
      // Skip the degenerate triangles at the poles.
      if (i != 0) AddTriangle(&mesh, a, b, a + 1);
      if (i != stacks - 1) AddTriangle(&mesh, a + 1, b, b + 1);
    }
  }
  return mesh;
}

MeshData MakeUnitCylinder(int segments) {
  MeshData mesh;
  // Side: smooth normals, two rings of vertices.
  for (int j = 0; j <= segments; ++j) {
    const double phi = 2.0 * kPi * j / segments;
    const double x = std::cos(phi), y = std::sin(phi);
    AddVertex(&mesh, x, y, -0.5, x, y, 0.0);
    AddVertex(&mesh, x, y, 0.5, x, y, 0.0);
  }
  for (int j = 0; j < segments; ++j) {
    const auto a = static_cast<std::uint32_t>(2 * j);
    AddTriangle(&mesh, a, a + 2, a + 1);
    AddTriangle(&mesh, a + 1, a + 2, a + 3);
  }
  // Caps: flat normals, a centre vertex and a fan.
  for (int sign : {1, -1}) {
    const std::uint32_t center = AddVertex(&mesh, 0, 0, 0.5 * sign, 0, 0, sign);
    const std::uint32_t first = center + 1;
    for (int j = 0; j <= segments; ++j) {
      const double phi = 2.0 * kPi * j / segments;
      AddVertex(&mesh, std::cos(phi), std::sin(phi), 0.5 * sign, 0, 0, sign);
    }
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = first + static_cast<std::uint32_t>(j);
      if (sign > 0) {
        AddTriangle(&mesh, center, a, a + 1);
      } else {
        AddTriangle(&mesh, center, a + 1, a);
      }
    }
  }
  return mesh;
}

}  // namespace naobox::render::internal
