// The skinned shark as a VTK actor: the core skins the mesh on the CPU (Simulation::frameAt),
// this copies the skinned model-space vertices into one vtkPolyData and places the actor with
// the frame's model-to-world matrix. Nothing is allocated per frame.
#pragma once

#include <glm/mat4x4.hpp>

#include <vtkSmartPointer.h>

#include "core/shark/SharkMesh.h"
#include "core/sim/Simulation.h"

class vtkActor;
class vtkMatrix4x4;
class vtkPolyData;

namespace sharksim::render {

class SharkActor {
 public:
  // Geometry, rest-pose normals and vertex colours of `mesh` (kept by reference: it must
  // outlive this actor; the Simulation owns it).
  explicit SharkActor(const SharkMesh& mesh);
  ~SharkActor();
  SharkActor(const SharkActor&) = delete;
  SharkActor& operator=(const SharkActor&) = delete;

  vtkActor* actor() const;
  vtkPolyData* polyData() const;
  // New vertex positions and normals from the frame's skinning, and its placement.
  void update(const SimFrame& frame);
  // Draws the animal `factor` times its size about its root (the path position), as a map
  // draws a symbol: a 2 m seal on a 1,000 km view is otherwise a fraction of a pixel.
  void setDisplayScale(double factor);
  double displayScale() const { return display_scale_; }
  // World bounds after the last update (xmin, xmax, ymin, ymax, zmin, zmax).
  void worldBounds(double bounds[6]) const;

 private:
  const SharkMesh& mesh_;
  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkMatrix4x4> model_to_world_;
  glm::dmat4 placed_{1.0};  // the frame's model-to-world, before the display scale
  glm::dvec3 root_{0.0};
  double display_scale_ = 1.0;
  void place();
};

// The enlargement that makes an animal `body_px` long on screen at least `min_px` long: 1 when
// it already is, else the next of 2, 5, 10, 20, 50... so the factor the HUD states changes
// seldom and reads at a glance.
double glyphFactor(double body_px, double min_px = 32.0);

}  // namespace sharksim::render
