#include "robot_view.h"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLight.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <utility>

#include "ergon/base/error.h"
#include "ergon/geometry/mesh.h"
#include "ergon/scene/joint_values.h"
#include "ergon/scene/part_mesh.h"
#include "ergon/scene/script_parser.h"

namespace ergon::visual {
namespace {

// Copies `t` into the VTK matrix `m`.
void setMatrix(vtkMatrix4x4* m, const Eigen::Isometry3d& t) {
  const Eigen::Matrix4d& a = t.matrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m->SetElement(r, c, a(r, c));
  m->Modified();
}

// [characters] the width of a warning line in the window (800 pixels at 14 points).
constexpr std::size_t kWarningColumns = 90;

// `text` broken at spaces into lines of at most `columns` characters (longer words stay whole).
std::string wrapped(const std::string& text, std::size_t columns) {
  std::string out, line, word;
  auto flushWord = [&] {
    if (word.empty()) return;
    if (!line.empty() && line.size() + 1 + word.size() > columns) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (char c : text) {
    if (c == ' ')
      flushWord();
    else
      word += c;
  }
  flushWord();
  return out + line;
}

// A vtkPolyData of `mesh`'s points (as floats) and triangles, without normals.
vtkSmartPointer<vtkPolyData> rawPolyData(const geometry::TriangleMesh& mesh) {
  // Points as floats (what the renderer uploads) and triangles as one offsets and one
  // connectivity array, filled in bulk.
  auto coordinates = vtkSmartPointer<vtkFloatArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(mesh.vertices.size()));
  float* xyz = coordinates->GetPointer(0);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    *xyz++ = static_cast<float>(v.x());
    *xyz++ = static_cast<float>(v.y());
    *xyz++ = static_cast<float>(v.z());
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  const auto triangles = static_cast<vtkIdType>(mesh.triangles.size());
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(triangles + 1);
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfTuples(3 * triangles);
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* ids = connectivity->GetPointer(0);
  for (vtkIdType t = 0; t <= triangles; ++t)
    offset[t] = 3 * t;
  for (const std::array<int, 3>& tri : mesh.triangles) {
    *ids++ = tri[0];
    *ids++ = tri[1];
    *ids++ = tri[2];
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  auto raw = vtkSmartPointer<vtkPolyData>::New();
  raw->SetPoints(points);
  raw->SetPolys(cells);
  return raw;
}

}  // namespace

vtkSmartPointer<vtkPolyData> toPolyData(const geometry::TriangleMesh& mesh) {
  vtkSmartPointer<vtkPolyData> raw = rawPolyData(mesh);
  if (mesh.triangles.size() > kSmoothedTriangles) return raw;

  // Normals: smooth across shallow edges, split at sharp ones; orientation as in the mesh.
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputData(raw);
  normals->SetFeatureAngle(30.0);
  normals->SplittingOn();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> out = normals->GetOutput();
  return out;
}

vtkSmartPointer<vtkPolyData> toPolyData(const geometry::TriangleMesh& mesh,
                                        const std::vector<Eigen::Vector3f>& normals) {
  ERGON_ASSERT(normals.size() == mesh.vertices.size());
  vtkSmartPointer<vtkPolyData> data = rawPolyData(mesh);
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(normals.size()));
  float* xyz = array->GetPointer(0);
  for (const Eigen::Vector3f& n : normals) {
    *xyz++ = n.x();
    *xyz++ = n.y();
    *xyz++ = n.z();
  }
  data->GetPointData()->SetNormals(array);
  return data;
}

// A tip trail: line segments through tip positions, in one colour, unlit.
struct RobotView::Trail {
  vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkCellArray> lines = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkPolyData> data = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();

  Trail(vtkRenderer* renderer, const double colour[3], double width, bool visible) {
    data->SetPoints(points);
    data->SetLines(lines);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(data);
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetLineWidth(static_cast<float>(width));
    actor->GetProperty()->LightingOff();
    actor->SetVisibility(visible ? 1 : 0);
    renderer->AddActor(actor);
  }
  void modified() {
    points->Modified();
    lines->Modified();
    data->Modified();
  }
  // Appends a point; a repeat of the last is skipped, past the cap the older half goes.
  void add(const Eigen::Vector3d& p) {
    const vtkIdType n = points->GetNumberOfPoints();
    if (n > 0) {
      double last[3];
      points->GetPoint(n - 1, last);
      if (last[0] == p.x() && last[1] == p.y() && last[2] == p.z()) return;
    }
    if (n >= static_cast<vtkIdType>(kTrailPoints)) {
      std::vector<Eigen::Vector3d> kept;
      for (vtkIdType i = n / 2; i < n; ++i) {
        double q[3];
        points->GetPoint(i, q);
        kept.emplace_back(q[0], q[1], q[2]);
      }
      kept.push_back(p);
      set(kept);
      return;
    }
    const vtkIdType id = points->InsertNextPoint(p.data());
    if (id > 0) {
      const vtkIdType segment[2] = {id - 1, id};
      lines->InsertNextCell(2, segment);
    }
    modified();
  }
  void set(const std::vector<Eigen::Vector3d>& tips) {
    points->Reset();
    lines->Reset();
    for (const Eigen::Vector3d& p : tips) {
      const vtkIdType id = points->InsertNextPoint(p.data());
      if (id == 0) continue;
      const vtkIdType segment[2] = {id - 1, id};
      lines->InsertNextCell(2, segment);
    }
    modified();
  }
};

void addLights(vtkRenderer* renderer, const scene::Scene& scene) {
  if (scene.lights.empty()) return;
  renderer->AutomaticLightCreationOff();
  for (const scene::Light& l : scene.lights) {
    auto light = vtkSmartPointer<vtkLight>::New();
    if (l.type == scene::LightType::kScene) light->SetLightTypeToSceneLight();
    if (l.type == scene::LightType::kCamera) light->SetLightTypeToCameraLight();
    if (l.type == scene::LightType::kHead) light->SetLightTypeToHeadlight();
    light->SetPosition(l.position.data());
    light->SetFocalPoint(l.focalPoint.data());
    light->SetColor(l.colour.data());
    light->SetIntensity(l.intensity);
    light->PositionalOff();
    renderer->AddLight(light);
  }
}

vtkSmartPointer<vtkRenderWindow> makeRenderWindow(const scene::Scene& scene, int width, int height,
                                                  bool offscreen) {
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetSize(width, height);
  window->SetWindowName(("ergon-visual: " + scene.robotName).c_str());
  if (offscreen) window->SetOffScreenRendering(1);
  return window;
}

RobotView::RobotView(const scene::Scene& scene, int width, int height, bool offscreen,
                     Detail detail)
    : RobotView(scene, makeRenderWindow(scene, width, height, offscreen),
                readPartMeshes(scene, detail)) {}

RobotView::RobotView(const scene::Scene& scene, vtkRenderWindow* window,
                     std::vector<PartMesh> meshes)
    : scene_(scene) {
  ERGON_ASSERT(meshes.size() == scene.parts.size());
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  window_ = window;
  window_->AddRenderer(renderer_);
  const Eigen::Vector3d bg = scene.background.value_or(
      Eigen::Vector3d(kDefaultBackground[0], kDefaultBackground[1], kDefaultBackground[2]));
  renderer_->SetBackground(bg.x(), bg.y(), bg.z());

  // One actor per part: its mesh (a large one coarse first, the whole kept for later, its VTK
  // data made when it is shown), colour and opacity; placed through a user matrix. The meshes
  // go as their VTK data is made; their boxes, warnings and scales stay (key m).
  offersRescale_ = window_->GetOffScreenRendering() == 0;
  for (std::size_t i = 0; i < scene.parts.size(); ++i) {
    const scene::Part& part = scene.parts[i];
    PartMesh& data = meshes[i];
    partWarnings_.push_back(data.warnings);
    millimetres_.push_back(data.millimetres);
    scales_.push_back(part.scale);
    reloads_.emplace_back();
    partBoxes_.push_back(data.mesh.boundingBox());
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    if (data.coarse.triangles.empty()) {
      mapper->SetInputData(toPolyData(data.mesh));
      fullMeshes_.push_back(nullptr);
    } else {
      mapper->SetInputData(toPolyData(data.coarse, data.coarseNormals));
      fullMeshes_.push_back(std::make_unique<geometry::TriangleMesh>(std::move(data.mesh)));
    }
    data = PartMesh{};
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(part.colour.x(), part.colour.y(), part.colour.z());
    actor->GetProperty()->SetOpacity(part.opacity);
    actor->GetProperty()->SetSpecular(0.3);
    actor->GetProperty()->SetSpecularPower(30.0);
    auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
    actor->SetUserMatrix(matrix);
    renderer_->AddActor(actor);
    actors_.push_back(actor);
    matrices_.push_back(matrix);
  }

  // The base frame's axes, sized after the parts at home.
  axes_ = vtkSmartPointer<vtkAxesActor>::New();
  auto baseMatrix = vtkSmartPointer<vtkMatrix4x4>::New();
  setMatrix(baseMatrix, scene.baseInScene);
  auto baseTransform = vtkSmartPointer<vtkTransform>::New();
  baseTransform->SetMatrix(baseMatrix);
  axes_->SetUserTransform(baseTransform);
  axes_->SetTotalLength(0.1, 0.1, 0.1);
  axes_->SetShaftTypeToCylinder();
  axes_->SetCylinderRadius(0.02);
  axes_->SetConeRadius(0.3);
  axes_->SetXAxisLabelText("x0");
  axes_->SetYAxisLabelText("y0");
  axes_->SetZAxisLabelText("z0");
  for (vtkCaptionActor2D* c : {axes_->GetXAxisCaptionActor2D(), axes_->GetYAxisCaptionActor2D(),
                               axes_->GetZAxisCaptionActor2D()}) {
    c->GetTextActor()->SetTextScaleModeToNone();
    c->GetCaptionTextProperty()->SetFontSize(14);
  }
  renderer_->AddActor(axes_);

  // The tip marker: a sphere (sized by fitToReach), in a colour of its own.
  tipSphere_ = vtkSmartPointer<vtkSphereSource>::New();
  tipSphere_->SetThetaResolution(24);
  tipSphere_->SetPhiResolution(16);
  auto sphereMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  sphereMapper->SetInputConnection(tipSphere_->GetOutputPort());
  tipMarker_ = vtkSmartPointer<vtkActor>::New();
  tipMarker_->SetMapper(sphereMapper);
  tipMarker_->GetProperty()->SetColor(kTipColour[0], kTipColour[1], kTipColour[2]);
  tipMarker_->GetProperty()->SetAmbient(0.5);
  renderer_->AddActor(tipMarker_);
  // The further tips (of the other branches of a tree) get the same marker.
  for (std::size_t k = 0; k < scene.moreTips.size(); ++k) {
    auto marker = vtkSmartPointer<vtkActor>::New();
    marker->SetMapper(sphereMapper);
    marker->SetProperty(tipMarker_->GetProperty());
    renderer_->AddActor(marker);
    moreTipMarkers_.push_back(marker);
  }

  // The ground grid's lines (made by fitToReach) and its spacing as text.
  gridData_ = vtkSmartPointer<vtkPolyData>::New();
  auto gridMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  gridMapper->SetInputData(gridData_);
  gridActor_ = vtkSmartPointer<vtkActor>::New();
  gridActor_->SetMapper(gridMapper);
  gridActor_->GetProperty()->SetColor(kGridColour[0], kGridColour[1], kGridColour[2]);
  gridActor_->GetProperty()->SetLineWidth(1.0);
  gridActor_->GetProperty()->LightingOff();
  renderer_->AddActor(gridActor_);
  gridText_ = vtkSmartPointer<vtkTextActor>::New();
  gridText_->GetTextProperty()->SetFontSize(14);
  gridText_->GetTextProperty()->SetColor(0.75, 0.78, 0.85);
  gridText_->GetTextProperty()->SetJustificationToRight();
  gridText_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  gridText_->GetPositionCoordinate()->SetValue(0.99, 0.02);
  renderer_->AddActor2D(gridText_);
  fitToReach();

  // The tip trail: line segments through the tip positions, hidden until asked for.
  trails_.push_back(std::make_unique<Trail>(renderer_, kTrailColour, 3.0, false));

  // The text line (joint values, time, messages).
  text_ = vtkSmartPointer<vtkTextActor>::New();
  text_->GetTextProperty()->SetFontSize(16);
  text_->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
  text_->SetDisplayPosition(10, 10);
  renderer_->AddActor2D(text_);

  // The warnings of reading the meshes: on stderr, and on the window's top line.
  warningText_ = vtkSmartPointer<vtkTextActor>::New();
  warningText_->GetTextProperty()->SetFontSize(14);
  warningText_->GetTextProperty()->SetColor(kWarningColour[0], kWarningColour[1],
                                            kWarningColour[2]);
  warningText_->GetTextProperty()->SetVerticalJustificationToTop();
  warningText_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  warningText_->GetPositionCoordinate()->SetValue(0.01, 0.98);
  renderer_->AddActor2D(warningText_);
  showWarnings();
  for (const std::string& w : warnings_)
    std::cerr << "ergon-visual: warning: " << w << std::endl;

  // The script's lights (none: VTK's automatic headlight).
  addLights(renderer_, scene);

  setPose(scene::poseAt(scene, scene::homeValues(scene)));
  resetCamera();
}

RobotView::~RobotView() = default;

vtkRenderWindow* RobotView::window() const {
  return window_;
}

vtkRenderer* RobotView::renderer() const {
  return renderer_;
}

void RobotView::setPose(const scene::Pose& pose, std::size_t robot) {
  ERGON_ASSERT(robot <= ghosts_.size());
  if (robot > 0) {
    const Ghost& ghost = ghosts_[robot - 1];
    for (std::size_t i = 0; i < ghost.matrices.size(); ++i)
      setMatrix(ghost.matrices[i], pose.partInScene[i]);
    return;
  }
  // The tip marker follows the tip.
  if (tipMarker_)
    tipMarker_->SetPosition(pose.tipInScene.x(), pose.tipInScene.y(), pose.tipInScene.z());
  for (std::size_t k = 0; k < moreTipMarkers_.size() && k < pose.moreTipsInScene.size(); ++k) {
    const Eigen::Vector3d& p = pose.moreTipsInScene[k];
    moreTipMarkers_[k]->SetPosition(p.x(), p.y(), p.z());
  }
  // Links whose joint is outside its limits.
  std::set<int> flagged;
  for (const scene::LimitViolation& v : pose.outsideLimits)
    flagged.insert(v.joint);
  for (std::size_t i = 0; i < actors_.size(); ++i) {
    const scene::Part& part = scene_.parts[i];
    setMatrix(matrices_[i], pose.partInScene[i]);
    const auto link = static_cast<std::size_t>(part.link);
    const Eigen::Vector3d colour =
        link < linkColours_.size() && linkColours_[link] ? *linkColours_[link] : part.colour;
    if (flagged.count(part.link) != 0)
      actors_[i]->GetProperty()->SetColor(kLimitRed[0], kLimitRed[1], kLimitRed[2]);
    else
      actors_[i]->GetProperty()->SetColor(colour.x(), colour.y(), colour.z());
  }
}

std::size_t RobotView::addGhost(const Eigen::Vector3d& colour, double opacity) {
  // The script's parts again, sharing their meshes, in one colour and translucent.
  Ghost ghost;
  ghost.colour = colour;
  for (const vtkSmartPointer<vtkActor>& original : actors_) {
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(original->GetMapper());
    actor->GetProperty()->SetColor(colour.x(), colour.y(), colour.z());
    actor->GetProperty()->SetOpacity(opacity);
    actor->GetProperty()->SetSpecular(0.2);
    auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
    matrix->DeepCopy(original->GetUserMatrix());
    actor->SetUserMatrix(matrix);
    renderer_->AddActor(actor);
    ghost.actors.push_back(actor);
    ghost.matrices.push_back(matrix);
  }
  ghosts_.push_back(std::move(ghost));
  // Its trail, a little thinner than the script robot's.
  trails_.push_back(std::make_unique<Trail>(renderer_, colour.data(), 2.0, trailsVisible_));
  // Drawn in VTK's translucent pass, blended in order without depth peeling (which does not
  // combine with the window's multisampling here: the ghosts were not drawn at all).
  return ghosts_.size();
}

void RobotView::setLinkColour(int link, const std::optional<Eigen::Vector3d>& colour) {
  ERGON_ASSERT(link >= 0);
  const auto at = static_cast<std::size_t>(link);
  if (linkColours_.size() <= at) linkColours_.resize(at + 1);
  linkColours_[at] = colour;
}

void RobotView::setPowerScale(double largest) {
  ERGON_ASSERT(largest > 0.0);
  // Blue (absorbed) through grey (none) to red (delivered), linear in watts.
  powerColours_ = vtkSmartPointer<vtkLookupTable>::New();
  const int n = 255;
  powerColours_->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    const double u = 2.0 * i / (n - 1) - 1.0;  // -1 .. 1
    const double grey = 0.8;
    const Eigen::Vector3d end =
        u < 0 ? Eigen::Vector3d(0.15, 0.35, 1.0) : Eigen::Vector3d(1.0, 0.2, 0.1);
    const Eigen::Vector3d c =
        (1.0 - std::abs(u)) * Eigen::Vector3d::Constant(grey) + std::abs(u) * end;
    powerColours_->SetTableValue(i, c.x(), c.y(), c.z(), 1.0);
  }
  powerColours_->SetTableRange(-largest, largest);
  powerColours_->Build();
  if (!powerBar_) {
    powerBar_ = vtkSmartPointer<vtkScalarBarActor>::New();
    powerBar_->SetTitle("power [W]");
    powerBar_->SetNumberOfLabels(5);
    powerBar_->SetLabelFormat("%.3g");
    powerBar_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    powerBar_->GetPositionCoordinate()->SetValue(0.88, 0.3);
    powerBar_->SetWidth(0.1);
    powerBar_->SetHeight(0.6);
    powerBar_->GetTitleTextProperty()->SetFontSize(14);
    powerBar_->GetLabelTextProperty()->SetFontSize(12);
    powerBar_->UnconstrainedFontSizeOn();
    renderer_->AddActor2D(powerBar_);
  }
  powerBar_->SetLookupTable(powerColours_);
  powerScale_ = largest;
}

Eigen::Vector3d RobotView::powerColour(double watts) const {
  ERGON_ASSERT(powerColours_);
  double rgb[3];
  powerColours_->GetColor(watts, rgb);
  return {rgb[0], rgb[1], rgb[2]};
}

void RobotView::showPower(double scale, const std::vector<double>& watts) {
  if (scale != powerScale_) setPowerScale(scale);
  for (std::size_t j = 0; j < watts.size(); ++j)
    setLinkColour(static_cast<int>(j) + 1, powerColour(watts[j]));
}

void RobotView::setTrailVisible(bool visible) {
  trailsVisible_ = visible;
  for (const auto& trail : trails_)
    trail->actor->SetVisibility(visible ? 1 : 0);
}

bool RobotView::trailVisible() const {
  return trailsVisible_;
}

void RobotView::addTrailPoint(const Eigen::Vector3d& tipInScene, std::size_t robot) {
  ERGON_ASSERT(robot < trails_.size());
  trails_[robot]->add(tipInScene);
}

void RobotView::setTrail(const std::vector<Eigen::Vector3d>& tipsInScene, std::size_t robot) {
  ERGON_ASSERT(robot < trails_.size());
  trails_[robot]->set(tipsInScene);
}

std::size_t RobotView::trailSize(std::size_t robot) const {
  ERGON_ASSERT(robot < trails_.size());
  return static_cast<std::size_t>(trails_[robot]->points->GetNumberOfPoints());
}

void RobotView::setText(const std::string& text) {
  text_->SetInput(text.c_str());
}

void RobotView::resetCamera() {
  // The script's direction (or the front right, above: base x, -y, z), framing the reach.
  scene::Camera direction;
  if (scene_.camera) {
    direction = *scene_.camera;
  } else {
    const Eigen::Matrix3d r = scene_.baseInScene.linear();
    direction.focalPoint = Eigen::Vector3d::Zero();
    direction.position = r * Eigen::Vector3d(1.0, -1.3, 0.8);
    direction.viewUp = r * Eigen::Vector3d::UnitZ();
    direction.viewAngle = 30.0;
  }
  const int* size = window_->GetSize();
  const double aspect = size[1] > 0 ? static_cast<double>(size[0]) / size[1] : 4.0 / 3.0;
  const scene::View view = scene::frame(reach_.points, direction, aspect);
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetPosition(view.position.data());
  camera->SetFocalPoint(view.focalPoint.data());
  camera->SetViewUp(view.viewUp.data());
  camera->SetViewAngle(view.viewAngle);
  renderer_->ResetCameraClippingRange();
}

void RobotView::fitToReach() {
  // What the robot can occupy, from the parts' boxes: the camera's frame, the grid, the
  // marker's size.
  reach_ = scene::reachOf(scene_, partBoxes_);
  const double size = std::max(reach_.all.diagonal(), 1e-3);  // [m]

  // The tip marker: a sphere of 1.2 % of the reach.
  tipSphere_->SetRadius(0.012 * size);

  // The ground grid: lines in the floor plane under the reach (lowered by 0.1 % of the reach,
  // so that they never fight with the base's bottom face for depth), and its spacing as text.
  grid_ = scene::groundGrid(scene_, reach_);
  const Eigen::Vector3d below = -1e-3 * size * grid_.u.cross(grid_.v);
  auto gridPoints = vtkSmartPointer<vtkPoints>::New();
  auto gridLines = vtkSmartPointer<vtkCellArray>::New();
  const double half = 0.5 * (grid_.lines - 1) * grid_.spacing;
  for (int k = 0; k < grid_.lines; ++k) {
    const double offset = -half + k * grid_.spacing;
    for (const auto& [along, across] : {std::pair(grid_.u, grid_.v), std::pair(grid_.v, grid_.u)}) {
      const Eigen::Vector3d a = grid_.centre + below + offset * across - half * along;
      const Eigen::Vector3d b = grid_.centre + below + offset * across + half * along;
      const vtkIdType ids[2] = {gridPoints->InsertNextPoint(a.data()),
                                gridPoints->InsertNextPoint(b.data())};
      gridLines->InsertNextCell(2, ids);
    }
  }
  gridData_->SetPoints(gridPoints);
  gridData_->SetLines(gridLines);
  gridData_->Modified();
  char spacing[64];
  std::snprintf(spacing, sizeof spacing, "grid: %g m squares", grid_.spacing);
  gridText_->SetInput(spacing);
}

void RobotView::showWarnings() {
  // Each part's warnings (a window's millimetre warning naming the key that rescales it),
  // what the last reload of it said with its script line (never wrapped: it is to be copied),
  // then what key m said last.
  warnings_.clear();
  std::string lines;
  const auto add = [&lines](const std::string& text) {
    lines += (lines.empty() ? "" : "\n") + text;
  };
  for (std::size_t i = 0; i < partWarnings_.size(); ++i) {
    for (std::size_t k = 0; k < partWarnings_[i].size(); ++k) {
      std::string w = partWarnings_[i][k];
      if (offersRescale_ && millimetres_[i] && k + 1 == partWarnings_[i].size())
        w += std::string(" (key ") + kRescaleKey + " in the window reloads it at that scale)";
      warnings_.push_back(w);
      add(wrapped("warning: " + w, kWarningColumns));
    }
    if (!reloads_[i].what.empty()) {
      add(wrapped(reloads_[i].what, kWarningColumns));
      if (!reloads_[i].line.empty()) add("    " + reloads_[i].line);
    }
  }
  if (!rescaleStatus_.empty()) add(wrapped(rescaleStatus_, kWarningColumns));
  warningText_->SetInput(lines.c_str());
  warningText_->SetVisibility(lines.empty() ? 0 : 1);
}

std::size_t RobotView::rescaleMillimetreParts() {
  // Every part that looks like millimetres read again at 0.001 times the scale it is drawn
  // at, drawn whole; the others untouched.
  rescaleStatus_.clear();
  if (std::find(millimetres_.begin(), millimetres_.end(), true) == millimetres_.end()) {
    rescaleStatus_ = std::string("key ") + kRescaleKey +
                     ": no part looks like millimetres; nothing was reloaded";
    std::cerr << "ergon-visual: " << rescaleStatus_ << std::endl;
    showWarnings();
    return 0;
  }
  std::size_t reloaded = 0;
  for (std::size_t i = 0; i < actors_.size(); ++i) {
    if (!millimetres_[i]) continue;
    scene::Part part = scene_.parts[i];
    part.scale = 0.001 * scales_[i];
    PartMesh data;
    try {
      data.mesh = scene::partMeshWithWarnings(part, data.warnings);
    } catch (const InputError& e) {
      // The file changed or went since it was read: say so, keep what is drawn.
      reloads_[i] = {std::string("cannot reload: ") + e.what(), ""};
      std::cerr << "ergon-visual: " << reloads_[i].what << std::endl;
      continue;
    }
    data.millimetres = scene::looksLikeMillimetres(part, data.mesh);
    partBoxes_[i] = data.mesh.boundingBox();
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actors_[i]->GetMapper());
    ERGON_ASSERT(mapper != nullptr);
    mapper->SetInputData(toPolyData(data.mesh));  // its ghosts share the mapper
    fullMeshes_[i] = nullptr;
    scales_[i] = part.scale;
    partWarnings_[i] = std::move(data.warnings);
    millimetres_[i] = data.millimetres;
    ++reloaded;

    // What it is now, and the line that keeps it so.
    const Eigen::Vector3d size = partBounds(i).size();
    char text[256];
    if (part.scale.x() == part.scale.y() && part.scale.x() == part.scale.z())
      std::snprintf(text, sizeof text, "scale %g", part.scale.x());
    else
      std::snprintf(text, sizeof text, "scale %g %g %g", part.scale.x(), part.scale.y(),
                    part.scale.z());
    std::string what = part.where + ": part " + part.name + " reloaded at " + text;
    std::snprintf(text, sizeof text, " (its bounds in the scene: %g x %g x %g m)", size.x(),
                  size.y(), size.z());
    what += text;
    what += "; to keep that scale, make line " + std::to_string(part.line) + " of the script:";
    reloads_[i] = {what, scene::partStatementWithScale(part, part.scale)};
    std::cerr << "ergon-visual: " << reloads_[i].what << "\n    " << reloads_[i].line << std::endl;
  }
  // The camera, the grid and the marker framed again on what the robot occupies now.
  if (reloaded > 0) {
    fitToReach();
    resetCamera();
  }
  showWarnings();
  return reloaded;
}

geometry::BoundingBox RobotView::partBounds(std::size_t part) const {
  ERGON_ASSERT(part < actors_.size());
  double b[6];
  actors_[part]->GetBounds(b);
  geometry::BoundingBox box;
  box.min = Eigen::Vector3d(b[0], b[2], b[4]);
  box.max = Eigen::Vector3d(b[1], b[3], b[5]);
  return box;
}

void RobotView::render() {
  renderer_->ResetCameraClippingRange();
  window_->Render();
}

bool RobotView::showFullDetail() {
  // The whole meshes into the parts' mappers (their ghosts share them).
  bool changed = false;
  for (std::size_t i = 0; i < actors_.size(); ++i) {
    if (!fullMeshes_[i]) continue;
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actors_[i]->GetMapper());
    if (mapper == nullptr) continue;
    mapper->SetInputData(toPolyData(*fullMeshes_[i]));
    fullMeshes_[i] = nullptr;
    changed = true;
  }
  return changed;
}

std::size_t RobotView::drawnTriangles() const {
  std::size_t triangles = 0;
  for (const vtkSmartPointer<vtkActor>& actor : actors_) {
    auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
    if (data != nullptr) triangles += static_cast<std::size_t>(data->GetNumberOfPolys());
  }
  return triangles;
}

double RobotView::writeSnapshot(const std::string& file) {
  const auto start = std::chrono::steady_clock::now();
  render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window_);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();  // just rendered: a second render would double the time
  grab->Update();
  // Write to a temporary name, then rename: a reader never sees a half-written file.
  const std::string partial = file + ".part";
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetFileName(partial.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  std::error_code ec;
  if (writer->GetErrorCode() != 0 || !std::filesystem::is_regular_file(partial, ec) ||
      std::filesystem::file_size(partial, ec) == 0) {
    std::filesystem::remove(partial, ec);
    throw Error("ergon-visual: cannot write the snapshot '" + file + "'");
  }
  std::filesystem::rename(partial, file, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    throw Error("ergon-visual: cannot write the snapshot '" + file + "': " + ec.message());
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace ergon::visual
