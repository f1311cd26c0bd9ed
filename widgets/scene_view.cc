#include "widgets/scene_view.h"

#include <QEvent>
#include <QToolButton>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <vector>

#include "core/sim/world.h"
#include "widgets/image_view.h"

namespace ag {
namespace {

vtkSmartPointer<vtkMatrix4x4> ToVtk(const Eigen::Isometry3d& t) {
  auto m = vtkSmartPointer<vtkMatrix4x4>::New();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m->SetElement(r, c, t.matrix()(r, c));
  return m;
}

vtkSmartPointer<vtkActor> ActorFor(vtkAlgorithmOutput* port, const QColor& colour,
                                   double opacity = 1.0) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour.redF(), colour.greenF(), colour.blueF());
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

// Polylines and points with per-vertex colours, rebuilt each frame.
struct LineSet {
  vtkSmartPointer<vtkPolyData> data = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();

  explicit LineSet(double width, double point_size = 1.0) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->SetScalarModeToUsePointData();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetLineWidth(width);
    actor->GetProperty()->SetPointSize(point_size);
    actor->GetProperty()->SetRenderPointsAsSpheres(point_size > 1.0);
    Clear();
  }
  void Clear() {
    points = vtkSmartPointer<vtkPoints>::New();
    lines = vtkSmartPointer<vtkCellArray>::New();
    verts = vtkSmartPointer<vtkCellArray>::New();
    colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
  }
  vtkIdType Add(const Eigen::Vector3d& p, const QColor& c) {
    const unsigned char rgb[3] = {static_cast<unsigned char>(c.red()),
                                  static_cast<unsigned char>(c.green()),
                                  static_cast<unsigned char>(c.blue())};
    colours->InsertNextTypedTuple(rgb);
    return points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  void Line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const QColor& c) {
    const vtkIdType ids[2] = {Add(a, c), Add(b, c)};
    lines->InsertNextCell(2, ids);
  }
  void Point(const Eigen::Vector3d& p, const QColor& c) {
    const vtkIdType id = Add(p, c);
    verts->InsertNextCell(1, &id);
  }
  void Commit() {
    data->SetPoints(points);
    data->SetLines(lines);
    data->SetVerts(verts);
    data->GetPointData()->SetScalars(colours);
    data->Modified();
  }
  int Points() const { return static_cast<int>(verts->GetNumberOfCells()); }

  vtkSmartPointer<vtkPoints> points;
  vtkSmartPointer<vtkCellArray> lines, verts;
  vtkSmartPointer<vtkUnsignedCharArray> colours;
};

}  // namespace

struct SceneView::Scene {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkActor> base, tilt, camera_body[2];
  LineSet frusta{1.5}, gaze{2.5}, person_axes{3.0}, candidates{1.0, 6.0};
  vtkSmartPointer<vtkActor> person_head, fixation;
  std::vector<vtkSmartPointer<vtkActor>> found, truth;
  vtkNew<vtkCubeSource> box_source;
  vtkNew<vtkSphereSource> sphere_source;
  int found_count = 0;
  bool gaze_visible = false;
};

SceneView::SceneView(QWidget* parent)
    : QWidget(parent), vtk_widget_(new QVTKOpenGLNativeWidget(this)),
      reset_button_(new QToolButton(this)), scene_(std::make_unique<Scene>()),
      render_timer_(new QTimer(this)) {
  render_timer_->setSingleShot(true);
  connect(render_timer_, &QTimer::timeout, this, [this] {
    if (dirty_) Render();
  });
  SetMaxRenderRateHz(15.0);
  Scene& s = *scene_;
  vtk_widget_->setRenderWindow(s.window);
  s.window->AddRenderer(s.renderer);
  s.renderer->SetBackground(0.12, 0.13, 0.16);
  s.sphere_source->SetThetaResolution(20);
  s.sphere_source->SetPhiResolution(14);
  s.base = ActorFor(s.box_source->GetOutputPort(), QColor(110, 110, 120));
  s.base->SetScale(0.16, 0.05, 0.12);
  s.tilt = ActorFor(s.box_source->GetOutputPort(), QColor(150, 150, 160));
  for (auto& body : s.camera_body)
    body = ActorFor(s.box_source->GetOutputPort(), QColor(70, 70, 80));
  s.person_head = ActorFor(s.sphere_source->GetOutputPort(), QColor(230, 180, 150), 0.55);
  s.fixation = ActorFor(s.sphere_source->GetOutputPort(), QColor(255, 60, 60));
  s.fixation->SetScale(0.02);
  for (vtkActor* a : {s.base.Get(), s.tilt.Get(), s.camera_body[0].Get(), s.camera_body[1].Get(),
                      s.person_head.Get(), s.fixation.Get(), s.frusta.actor.Get(),
                      s.gaze.actor.Get(), s.person_axes.actor.Get(), s.candidates.actor.Get()})
    s.renderer->AddActor(a);
  s.person_head->VisibilityOff();
  s.fixation->VisibilityOff();
  connect(reset_button_, &QToolButton::clicked, this, [this] {
    ResetView();
    Render();
  });
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(reset_button_, 0, Qt::AlignLeft);
  layout->addWidget(vtk_widget_, 1);
  setMinimumSize(320, 240);
  ResetView();
  Retranslate();
}

SceneView::~SceneView() = default;

void SceneView::SetGeometry(const HeadKinematics& kinematics, const ZoomCameraModel& camera) {
  kinematics_ = kinematics;
  camera_ = camera;
  const Eigen::Vector3d base = kinematics.WorldFromBase().translation();
  scene_->base->SetPosition(base.x(), base.y(), base.z());
}

void SceneView::SetWorld(const sim::World* world) {
  Scene& s = *scene_;
  for (auto& a : s.truth) s.renderer->RemoveActor(a);
  s.truth.clear();
  world_ = world;
  if (!world) return;
  const sim::Scenario& sc = world->GetScenario();
  const sim::WorldState st = world->StateAt(0.0);
  if (sc.table.present) {
    auto table = ActorFor(s.box_source->GetOutputPort(), QColor(150, 120, 90), 0.35);
    table->SetScale(sc.table.size_m.x(), 0.03, sc.table.size_m.z());
    table->SetPosition(sc.table.position_m.x(), sc.table.size_m.y() - 0.015,
                       sc.table.position_m.z());
    s.truth.push_back(table);
  }
  for (std::size_t i = 0; i < sc.objects.size(); ++i) {
    const sim::ObjectSpec& o = sc.objects[i];
    const QColor colour(static_cast<int>(o.colour_bgr.z()), static_cast<int>(o.colour_bgr.y()),
                        static_cast<int>(o.colour_bgr.x()));
    vtkSmartPointer<vtkActor> a;
    Eigen::Vector3d centre = i < st.objects.size() ? st.objects[i].centre_m : o.position_m;
    switch (o.type) {
      case sim::ObjectType::kCup: {
        vtkNew<vtkCylinderSource> cyl;  // along y, as the cup stands
        cyl->SetResolution(24);
        cyl->SetRadius(o.size_m.at(0));
        cyl->SetHeight(o.size_m.at(1));
        cyl->Update();
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        vtkNew<vtkPolyData> copy;
        copy->DeepCopy(cyl->GetOutput());
        mapper->SetInputData(copy);
        a = vtkSmartPointer<vtkActor>::New();
        a->SetMapper(mapper);
        a->GetProperty()->SetColor(colour.redF(), colour.greenF(), colour.blueF());
        centre = o.position_m + Eigen::Vector3d(0, o.size_m.at(1) / 2, 0);
        break;
      }
      case sim::ObjectType::kBox:
        a = ActorFor(s.box_source->GetOutputPort(), colour);
        a->SetScale(o.size_m.at(0), o.size_m.at(1), o.size_m.at(2));
        centre = o.position_m + Eigen::Vector3d(0, o.size_m.at(1) / 2, 0);
        break;
      case sim::ObjectType::kBall:
        a = ActorFor(s.sphere_source->GetOutputPort(), colour);
        a->SetScale(2 * o.size_m.at(0));
        break;
      case sim::ObjectType::kPoster:
        a = ActorFor(s.box_source->GetOutputPort(), colour);
        a->SetScale(o.size_m.at(0), o.size_m.at(1), 0.005);
        centre = o.position_m;
        break;
    }
    a->SetPosition(centre.x(), centre.y(), centre.z());
    a->SetOrientation(0, o.yaw_deg, 0);
    s.truth.push_back(a);
  }
  for (auto& a : s.truth) s.renderer->AddActor(a);
}

void SceneView::ShowSnapshot(const std::shared_ptr<const Snapshot>& snapshot) {
  Scene& s = *scene_;
  if (!snapshot) return;
  const Snapshot& snap = *snapshot;
  // The head: tilt platform and the two cameras with frusta 0.35 m deep.
  const Eigen::Isometry3d tilt = kinematics_.WorldFromTilt(snap.joints);
  s.tilt->SetUserMatrix(ToVtk(tilt));
  s.tilt->SetScale(0.26, 0.04, 0.08);
  s.frusta.Clear();
  const CameraIntrinsics k =
      camera_.AtZoom(std::clamp(snap.zoom, camera_.zoom_min, camera_.zoom_max));
  for (int e = 0; e < 2; ++e) {
    const Eye eye = e == 0 ? Eye::kLeft : Eye::kRight;
    const Eigen::Isometry3d cam = kinematics_.WorldFromCamera(snap.joints, eye);
    s.camera_body[e]->SetUserMatrix(ToVtk(cam));
    s.camera_body[e]->SetScale(0.04, 0.04, 0.06);
    const double depth = 0.35;
    const double hx = depth * k.width / 2.0 / k.fx, hy = depth * k.height / 2.0 / k.fy;
    const Eigen::Vector3d o = cam.translation();
    const Eigen::Vector3d c[4] = {cam * Eigen::Vector3d(-hx, -hy, depth),
                                  cam * Eigen::Vector3d(hx, -hy, depth),
                                  cam * Eigen::Vector3d(hx, hy, depth),
                                  cam * Eigen::Vector3d(-hx, hy, depth)};
    const QColor colour = e == 0 ? QColor(255, 220, 80) : QColor(120, 200, 255);
    for (int i = 0; i < 4; ++i) {
      s.frusta.Line(o, c[i], colour);
      s.frusta.Line(c[i], c[(i + 1) % 4], colour);
    }
  }
  s.frusta.Commit();
  // The person: truth in simulation, else the gaze sensor's head position.
  s.person_axes.Clear();
  std::optional<Eigen::Isometry3d> head;
  if (world_) {
    const sim::WorldState st = world_->StateAt(snap.t_s);
    if (st.person.present) head = st.person.world_from_head;
  } else if (snap.gaze) {
    head = Eigen::Isometry3d(Eigen::Translation3d(snap.gaze->origin_m));
  }
  s.person_head->SetVisibility(head.has_value());
  if (head) {
    const Eigen::Vector3d h = head->translation();
    s.person_head->SetPosition(h.x(), h.y(), h.z());
    s.person_head->SetScale(0.16, 0.22, 0.18);
    const Eigen::Vector3d o = head->translation();
    s.person_axes.Line(o, *head * Eigen::Vector3d(0.15, 0, 0), QColor(230, 50, 50));
    s.person_axes.Line(o, *head * Eigen::Vector3d(0, 0.15, 0), QColor(50, 200, 50));
    s.person_axes.Line(o, *head * Eigen::Vector3d(0, 0, 0.15), QColor(60, 100, 240));
  }
  s.person_axes.Commit();
  // The gaze line (the search's, else the newest gaze sample's) and the candidates.
  s.gaze.Clear();
  s.candidates.Clear();
  const std::optional<GazeLine> line = snap.search_line ? snap.search_line : snap.last_line;
  if (line) {
    s.gaze.Line(line->PointAt(0.0), line->PointAt(1.0), QColor(0, 230, 230));
    double lo = 0, hi = 1;
    if (!snap.ncc_curve.empty()) {
      lo = hi = snap.ncc_curve.front().second;
      for (const auto& c : snap.ncc_curve) lo = std::min(lo, c.second), hi = std::max(hi, c.second);
    }
    for (const auto& [d, score] : snap.ncc_curve)
      s.candidates.Point(line->PointAt(d), ScoreColour(score, lo, hi));
  } else if (snap.gaze) {
    s.gaze.Line(snap.gaze->origin_m, snap.gaze->origin_m + snap.gaze->direction.normalized(),
                QColor(0, 160, 160));
  }
  s.gaze_visible = line.has_value() || snap.gaze.has_value();
  s.gaze.Commit();
  s.candidates.Commit();
  s.fixation->SetVisibility(snap.fixation_target_m.has_value());
  if (snap.fixation_target_m) s.fixation->SetPosition(snap.fixation_target_m->x(), snap.fixation_target_m->y(),
                                                  snap.fixation_target_m->z());
  // Found objects: green spheres.
  while (s.found.size() < snap.found_points_m.size()) {
    auto a = ActorFor(s.sphere_source->GetOutputPort(), QColor(40, 230, 60), 0.6);
    a->SetScale(0.10);  // 5 cm radius: visible around the object it marks
    s.renderer->AddActor(a);
    s.found.push_back(a);
  }
  for (std::size_t i = 0; i < s.found.size(); ++i) {
    const bool shown = i < snap.found_points_m.size();
    s.found[i]->SetVisibility(shown);
    if (shown) {
      const Eigen::Vector3d& p = snap.found_points_m[i];
      s.found[i]->SetPosition(p.x(), p.y(), p.z());
    }
  }
  s.found_count = static_cast<int>(snap.found_points_m.size());
  dirty_ = true;
  if (!render_timer_->isActive()) render_timer_->start();
}

void SceneView::SetMaxRenderRateHz(double hz) {
  render_timer_->setInterval(static_cast<int>(1000.0 / std::max(1.0, hz)));
}

void SceneView::ResetView() {
  vtkCamera* c = scene_->renderer->GetActiveCamera();
  // Behind, above and to the right of the head, looking over it at the person and the table.
  c->SetPosition(-1.7, 2.2, -1.5);
  c->SetFocalPoint(0.0, 1.0, 0.7);
  c->SetViewUp(0, 1, 0);
  c->SetViewAngle(40);
  scene_->renderer->ResetCameraClippingRange();
}

void SceneView::Render() {
  dirty_ = false;
  scene_->renderer->ResetCameraClippingRange();
  vtk_widget_->renderWindow()->Render();
  vtk_widget_->update();
}

int SceneView::CandidateCount() const { return scene_->candidates.Points(); }
int SceneView::FoundCount() const { return scene_->found_count; }
int SceneView::TrueObjectCount() const { return static_cast<int>(scene_->truth.size()); }
bool SceneView::GazeLineVisible() const { return scene_->gaze_visible; }

void SceneView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) Retranslate();
  QWidget::changeEvent(event);
}

void SceneView::Retranslate() {
  reset_button_->setText(tr("Reset view"));
  reset_button_->setToolTip(tr("Back to the default viewpoint (drag to orbit, wheel to zoom)"));
}

}  // namespace ag
