#pragma once
// RobotView: the VTK scene of a visual script — one actor per part (its mesh as vtkPolyData,
// colour, opacity, a user matrix from scene::poseAt), the base frame's axes, a marker at every
// tip, a text line, the script's camera, lights and background — and snapshots of it as PNG
// files.

#include <vtkSmartPointer.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ergon/geometry/mesh.h"
#include "ergon/scene/framing.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/scene.h"
#include "part_meshes.h"

class vtkActor;
class vtkCellArray;
class vtkPoints;
class vtkAxesActor;
class vtkMatrix4x4;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderer;
class vtkTextActor;
class vtkLookupTable;
class vtkScalarBarActor;
class vtkSphereSource;

namespace ergon::visual {

/// The background [RGB in 0..1] when the script gives none.
inline constexpr double kDefaultBackground[3] = {0.12, 0.13, 0.16};
/// The colour [RGB in 0..1] of a part whose joint is outside its limits.
inline constexpr double kLimitRed[3] = {1.0, 0.0, 0.0};
/// The colour [RGB in 0..1] of the tip trail.
inline constexpr double kTrailColour[3] = {1.0, 0.85, 0.1};
/// The colours of the ghosts of a replay of several runs, in order (then again from the first);
/// the ones nearest the script robot's yellow trail and the power view's red come last.
struct GhostColour {
  const char* name;
  double rgb[3];  ///< [RGB in 0..1]
};
inline constexpr GhostColour kGhostColours[] = {
    {"blue", {0.25, 0.55, 1.0}}, {"green", {0.3, 0.9, 0.3}},   {"magenta", {0.95, 0.3, 0.9}},
    {"cyan", {0.2, 0.9, 0.9}},   {"orange", {1.0, 0.45, 0.1}}, {"white", {0.95, 0.95, 0.95}}};
/// The opacity of a ghost's parts (0..1).
inline constexpr double kGhostOpacity = 0.4;
/// The colour [RGB in 0..1] of the tip marker (a sphere at the tip).
inline constexpr double kTipColour[3] = {0.1, 0.85, 1.0};
/// The colour [RGB in 0..1] of the ground grid's lines.
inline constexpr double kGridColour[3] = {0.40, 0.43, 0.50};
/// The colour [RGB in 0..1] of the warnings shown at the top of the window.
inline constexpr double kWarningColour[3] = {1.0, 0.8, 0.2};
/// The key of a window that reloads the parts that look like millimetres at 0.001 times
/// their scale (RobotView::rescaleMillimetreParts).
inline constexpr char kRescaleKey = 'm';
/// The most points the tip trail keeps (past it the older half is dropped).
inline constexpr std::size_t kTrailPoints = 200000;

/// Meshes with more triangles than this are shaded flat (each triangle by its own normal,
/// which the renderer derives itself) instead of smoothed: computing split normals for a
/// million triangles took longer than reading them.
inline constexpr std::size_t kSmoothedTriangles = 200000;

/// A vtkPolyData (points as floats, triangles) holding `mesh`; up to kSmoothedTriangles
/// triangles with point normals for smooth shading of round parts and sharp edges kept
/// (feature angle 30°), above that without normals (flat shading).
vtkSmartPointer<vtkPolyData> toPolyData(const geometry::TriangleMesh& mesh);
/// A vtkPolyData holding `mesh` with the given unit point normals (dim vertices), for smooth
/// shading without computing them here.
vtkSmartPointer<vtkPolyData> toPolyData(const geometry::TriangleMesh& mesh,
                                        const std::vector<Eigen::Vector3f>& normals);

/// The render window of a view of `scene`: `width` x `height` pixels, named "ergon-visual:
/// ROBOT", off screen when `offscreen`; not opened yet (the interactor's Initialize or the
/// first render opens it).
vtkSmartPointer<vtkRenderWindow> makeRenderWindow(const scene::Scene& scene, int width, int height,
                                                  bool offscreen);

/// Adds the script's lights to `renderer` (none: VTK's automatic headlight stays).
void addLights(vtkRenderer* renderer, const scene::Scene& scene);

/// The VTK scene of one robot. Reads every part's mesh when made (InputError naming the
/// script line when one cannot be read); the reader's warnings (a part that looks like
/// millimetres, with the scale to use; in a window on screen naming kRescaleKey too) go to
/// stderr at once and stay on the window's top line (warnings()). The render window is made
/// but not opened: nothing touches the display until render() or writeSnapshot().
class RobotView {
 public:
  /// Builds the actors of `scene` (kept by reference; it must outlive the view) in a window of
  /// `width` x `height` pixels, off screen when `offscreen`; with Detail::CoarseFirst the
  /// large meshes are drawn coarse until showFullDetail().
  RobotView(const scene::Scene& scene, int width, int height, bool offscreen,
            Detail detail = Detail::Full);
  /// The same in `window` (makeRenderWindow; opened already or not) from `meshes`, the parts'
  /// meshes (dim scene.parts, readPartMeshes or PartMeshReader::take): a part with a coarse
  /// mesh is drawn from it until showFullDetail().
  RobotView(const scene::Scene& scene, vtkRenderWindow* window, std::vector<PartMesh> meshes);
  ~RobotView();
  RobotView(const RobotView&) = delete;
  RobotView& operator=(const RobotView&) = delete;

  /// Places every part by `pose` (partInScene) and colours red the parts of links whose
  /// joint is in pose.outsideLimits (the others get their script colour back). `robot` 0 is
  /// the robot of the script, 1..ghostCount() its ghosts (placed only: no limit colours, no
  /// tip marker).
  void setPose(const scene::Pose& pose, std::size_t robot = 0);
  /// Adds a ghost: every part once more, in one colour [RGB in 0..1] at `opacity` (0..1), with
  /// its own tip trail in that colour. Returns its robot number (1, 2, ...).
  std::size_t addGhost(const Eigen::Vector3d& colour, double opacity);
  std::size_t ghostCount() const { return ghosts_.size(); }
  /// Colours the parts of link `link` (1-based; 0 the base) of the script's robot, over their
  /// script colour (a joint outside its limits still shows red); none: the script's again.
  void setLinkColour(int link, const std::optional<Eigen::Vector3d>& colour);
  /// Power view: a colour bar in watts from -largest to +largest (right edge) and the colours
  /// of powerColour for that range; largest [W] > 0.
  void setPowerScale(double largest);
  /// The colour [RGB in 0..1] of `watts` on the power scale: blue (absorbed) through grey (0)
  /// to red (delivered), clamped to the scale's ends.
  Eigen::Vector3d powerColour(double watts) const;
  /// Power view of one moment: the scale at `scale` [W] > 0 (setPowerScale, only when it
  /// changed) and link j + 1 in the powerColour of `watts[j]` [W] (joint j drives link j + 1).
  void showPower(double scale, const std::vector<double>& watts);
  /// The tip trails, the paths the tips have drawn: lines through tip positions in scene
  /// coordinates [m], hidden until setTrailVisible(true) (their points are kept either way).
  void setTrailVisible(bool visible);
  bool trailVisible() const;
  /// Appends a tip position to robot `robot`'s trail (a repeat of the last one is skipped).
  void addTrailPoint(const Eigen::Vector3d& tipInScene, std::size_t robot = 0);
  /// Replaces robot `robot`'s trail by these tip positions (empty: no trail).
  void setTrail(const std::vector<Eigen::Vector3d>& tipsInScene, std::size_t robot = 0);
  /// The number of points on robot `robot`'s trail.
  std::size_t trailSize(std::size_t robot = 0) const;
  /// The text shown in the lower left corner (several lines allowed).
  void setText(const std::string& text);
  /// The warnings of reading the parts' meshes as they are drawn now, one line each
  /// ("script:line: part NAME: ...").
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// Key kRescaleKey: reads every part that looks like millimetres (scene::looksLikeMillimetres
  /// of the mesh drawn) again at 0.001 times the scale it is drawn at and draws it whole; the
  /// other parts are not touched. For each, says on stderr and on the window's top line (in
  /// place of its warning) its bounds in the scene and the script line that keeps that scale
  /// ("script:line: part NAME reloaded at scale 0.001 (...); to keep that scale, make line N
  /// of the script:", then that line, scene::partStatementWithScale, on a line of its own);
  /// then frames the camera, the grid and the tip marker again on the reach. With no such
  /// part it says so ("no part looks like millimetres"). A file that cannot be read again is
  /// said so, its part kept as drawn. Returns the number of parts reloaded.
  std::size_t rescaleMillimetreParts();
  /// The bounds [m, scene coordinates] of part `part` (0-based, dim scene.parts) as drawn: its
  /// mesh placed by its last pose.
  geometry::BoundingBox partBounds(std::size_t part) const;
  /// The default view: from the direction of the script's camera (with its up and view
  /// angle; without one, from the front right and above), framing the robot at home and over
  /// its reach (scene::reachOf, scene::frame).
  void resetCamera();
  /// What the robot can occupy [m], scene coordinates (from the parts as drawn).
  const scene::Reach& reach() const { return reach_; }
  /// The ground grid under it (drawn, with its spacing in the lower right corner).
  const scene::Grid& grid() const { return grid_; }
  /// Renders one frame.
  void render();
  /// Replaces the coarse meshes of a Detail::CoarseFirst view by the full ones (for the next
  /// render); false when every part is drawn whole already.
  bool showFullDetail();
  /// The number of triangles the parts are drawn with now (their ghosts not counted).
  std::size_t drawnTriangles() const;
  /// Renders and writes the window's image to `file` (PNG). Returns the time taken [ms].
  /// Throws Error when the file cannot be written.
  double writeSnapshot(const std::string& file);

  /// The render window (for the interactor).
  vtkRenderWindow* window() const;
  /// The renderer.
  vtkRenderer* renderer() const;

 private:
  // Reach, grid and tip marker from partBoxes_ (made and after a reload).
  void fitToReach();
  // warnings_ and the window's top lines from the parts' warnings and reloads.
  void showWarnings();

  const scene::Scene& scene_;
  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  std::vector<vtkSmartPointer<vtkActor>> actors_;        // (dim parts)
  std::vector<vtkSmartPointer<vtkMatrix4x4>> matrices_;  // (dim parts) actor user matrices
  // (dim parts) the whole mesh of a part drawn coarse (its VTK data made when it is shown),
  // else null.
  std::vector<std::unique_ptr<geometry::TriangleMesh>> fullMeshes_;
  vtkSmartPointer<vtkAxesActor> axes_;
  // A ghost: an actor and a user matrix per part, and its colour.
  struct Ghost {
    std::vector<vtkSmartPointer<vtkActor>> actors;
    std::vector<vtkSmartPointer<vtkMatrix4x4>> matrices;
    Eigen::Vector3d colour;
  };
  std::vector<Ghost> ghosts_;
  // A tip trail: line segments through tip positions (robot_view.cpp), one per robot.
  struct Trail;
  std::vector<std::unique_ptr<Trail>> trails_;  // (dim 1 + ghosts) the script's robot first
  bool trailsVisible_ = false;
  std::vector<std::optional<Eigen::Vector3d>> linkColours_;  // by link (0 the base)
  vtkSmartPointer<vtkLookupTable> powerColours_;             // power view: W to colour
  vtkSmartPointer<vtkScalarBarActor> powerBar_;
  double powerScale_ = 0.0;  // [W] the scale of powerColours_ (0: none yet)
  vtkSmartPointer<vtkTextActor> text_;
  vtkSmartPointer<vtkTextActor> warningText_;              // the warnings, top left
  vtkSmartPointer<vtkSphereSource> tipSphere_;             // its geometry
  vtkSmartPointer<vtkActor> tipMarker_;                    // a sphere at the tip
  std::vector<vtkSmartPointer<vtkActor>> moreTipMarkers_;  // (dim moreTips) one at each other
  vtkSmartPointer<vtkPolyData> gridData_;                  // the ground grid's lines
  vtkSmartPointer<vtkActor> gridActor_;                    // drawn
  vtkSmartPointer<vtkTextActor> gridText_;                 // its spacing, lower right
  scene::Reach reach_;
  scene::Grid grid_;
  std::vector<std::string> warnings_;
  // Per part (dim parts): its mesh's box [m, own coordinates at its scale], the reader's
  // warnings, whether it looks like millimetres, the scale it is drawn at (the script's,
  // until key m) and what its last reload said (what, and the script line; empty: none).
  std::vector<geometry::BoundingBox> partBoxes_;
  std::vector<std::vector<std::string>> partWarnings_;
  std::vector<bool> millimetres_;
  std::vector<Eigen::Vector3d> scales_;
  struct Reload {
    std::string what;
    std::string line;
  };
  std::vector<Reload> reloads_;
  std::string rescaleStatus_;   // what key m said when there was nothing to reload
  bool offersRescale_ = false;  // a window on screen: the warnings name kRescaleKey
};

}  // namespace ergon::visual
