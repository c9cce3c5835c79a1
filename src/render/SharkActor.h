// The skinned shark as a VTK actor: the core skins the mesh on the CPU (Simulation::frameAt),
// this copies the skinned model-space vertices into one vtkPolyData and places the actor with
// the frame's model-to-world matrix. Nothing is allocated per frame.
#pragma once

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
  // World bounds after the last update (xmin, xmax, ymin, ymax, zmin, zmax).
  void worldBounds(double bounds[6]) const;

 private:
  const SharkMesh& mesh_;
  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkActor> actor_;
  vtkSmartPointer<vtkMatrix4x4> model_to_world_;
};

}  // namespace sharksim::render
