#include "window_start.h"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <string>
#include <utility>

namespace ergon::visual {
namespace {

// An actor drawing `data` as a part is drawn (lit, with its specular highlight).
vtkSmartPointer<vtkActor> litActor(vtkPolyData* data) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(30.0);
  return actor;
}

// Stand-ins of what a robot's first frame draws, in `renderer`: a sphere with point normals
// (a coarse or small part, the tip marker), unlit lines (the grid, the trail), the base
// frame's axes. (A large part drawn whole, without normals, comes in the second frame: its
// shader is compiled then.)
void addStandIns(vtkRenderer* renderer) {
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->Update();
  renderer->AddActor(litActor(sphere->GetOutput()));

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(0.0, 0.0, 0.0);
  points->InsertNextPoint(1.0, 0.0, 0.0);
  const vtkIdType ends[2] = {0, 1};
  auto line = vtkSmartPointer<vtkCellArray>::New();
  line->InsertNextCell(2, ends);
  auto lines = vtkSmartPointer<vtkPolyData>::New();
  lines->SetPoints(points);
  lines->SetLines(line);
  vtkSmartPointer<vtkActor> unlit = litActor(lines);
  unlit->GetProperty()->LightingOff();
  renderer->AddActor(unlit);

  auto axes = vtkSmartPointer<vtkAxesActor>::New();
  axes->SetShaftTypeToCylinder();
  renderer->AddActor(axes);
  renderer->ResetCamera();
}

}  // namespace

OpenedWindow openWindow(const scene::Scene& scene, int width, int height, PartMeshReader& meshes,
                        WindowStartTimes* times) {
  // The window and its interactor; Initialize opens the X window and makes the context.
  OpenedWindow opened;
  opened.window = makeRenderWindow(scene, width, height, false);
  opened.interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  opened.interactor->SetRenderWindow(opened.window);
  opened.interactor->Initialize();
  if (times) times->opened = std::chrono::steady_clock::now();

  // While the meshes are read: a frame of stand-ins, not shown (their shaders compiled),
  // then the background and a line saying what is going on.
  {
    auto waiting = vtkSmartPointer<vtkRenderer>::New();
    const Eigen::Vector3d bg = scene.background.value_or(
        Eigen::Vector3d(kDefaultBackground[0], kDefaultBackground[1], kDefaultBackground[2]));
    waiting->SetBackground(bg.x(), bg.y(), bg.z());
    addLights(waiting, scene);
    auto line = vtkSmartPointer<vtkTextActor>::New();
    line->SetInput(("reading the meshes of " + std::to_string(scene.parts.size()) + " part" +
                    (scene.parts.size() == 1 ? "" : "s") + " ...")
                       .c_str());
    line->GetTextProperty()->SetFontSize(16);
    line->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
    line->SetDisplayPosition(10, 10);
    waiting->AddActor2D(line);
    opened.window->AddRenderer(waiting);
    addStandIns(waiting);
    opened.window->SwapBuffersOff();
    opened.window->Render();
    opened.window->SwapBuffersOn();
    waiting->RemoveAllViewProps();
    waiting->AddActor2D(line);
    opened.window->Render();
    opened.window->RemoveRenderer(waiting);
  }
  if (times) times->waiting = std::chrono::steady_clock::now();

  // The meshes (the worker joined), then their view on this thread.
  std::vector<PartMesh> read = meshes.take();
  if (times) times->read = std::chrono::steady_clock::now();
  opened.view = std::make_unique<RobotView>(scene, opened.window, std::move(read));
  return opened;
}

}  // namespace ergon::visual
