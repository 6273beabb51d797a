// The topology graph editor through real mouse events: every sample opens with one node per
// body (plus the ground) and one edge per hinge, loop-closing hinges as the compiler finds them;
// a body added by double-click, a hinge by dragging from a node's port, a node move as one undo
// step, rename in place, and a 3-body chain with a wheel built from an empty document in few
// gestures (issue: <= 15), which then compiles with the expected states.
#include <QGraphicsItem>
#include <QListWidget>
#include <QUndoStack>

#include "app/workbench/main_window.h"
#include "app/workbench/start_page.h"
#include "core/model/model.h"
#include "tests/gui/workbench_test_util.h"
#include "widgets/topology_items.h"
#include "widgets/topology_scene.h"

using flexdyn::io::SpecSection;
using flexdyn::widgets::TopologyScene;
using flexdyn::workbench::MainWindow;
namespace t = flexdyn::workbench::test;

class WorkbenchGraphTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> NewWindow() {
    auto window = std::make_unique<MainWindow>(QString(), 0);
    window->resize(1400, 900);
    window->show();
    window->showStartPage(false);
    [&] { QVERIFY(QTest::qWaitForWindowExposed(window.get())); }();
    // Focus and shortcuts need Qt's active window; without a window manager (Xvfb) nothing
    // activates it, so set it.
    QApplication::setActiveWindow(window.get());
    return window;
  }
  static QWidget* Viewport(MainWindow* w) { return w->topologyView()->viewport(); }
  static QPoint ToView(MainWindow* w, const QPointF& scene) { return w->topologyView()->mapFromScene(scene); }
  static QPoint PortOf(MainWindow* w, const QString& node) {
    return ToView(w, w->topologyScene()->portScenePosition(node));
  }
  static QPoint CenterOf(MainWindow* w, const QString& node) {
    return ToView(w, w->topologyScene()->nodeScenePosition(node));
  }
  // A free spot of the view: right of every item.
  static QPoint EmptySpot(MainWindow* w, double dy = 0) {
    const QRectF items = w->topologyScene()->itemsBoundingRect();
    return ToView(w, QPointF(items.right() + 120, items.top() + 40 + dy));
  }

 private slots:
  void everySampleShowsItsTopology() {
    for (const QString& path : t::SampleFiles()) {
      auto w = NewWindow();
      flexdyn::Diagnostics diagnostics;
      QVERIFY(w->document()->load(path, &diagnostics));
      QVERIFY2(!diagnostics.has_errors(), qPrintable(path));
      QVERIFY(t::WaitCompiled(w->document()));
      const std::shared_ptr<const flexdyn::Model> model = w->document()->model();
      QVERIFY2(model, qPrintable(path + ": " + QString::fromStdString(w->document()->diagnostics().FormatAll())));
      const auto& graph = w->topologyScene()->graph();
      QCOMPARE(graph.nodes.size(), model->num_bodies() + 1);
      QCOMPARE(graph.edges.size(), model->num_hinges());
      int loops = 0, node_items = 0, edge_items = 0;
      for (const auto& e : graph.edges) loops += e.loop;
      for (QGraphicsItem* item : w->topologyScene()->items()) {
        node_items += dynamic_cast<flexdyn::widgets::NodeItem*>(item) != nullptr;
        edge_items += dynamic_cast<flexdyn::widgets::EdgeItem*>(item) != nullptr;
      }
      QCOMPARE(node_items, model->num_bodies() + 1);
      QCOMPARE(edge_items, model->num_hinges());
      QCOMPARE(loops, static_cast<int>(model->loop_hinges().size()));
    }
  }

  void startPageListsTheSamples() {
    flexdyn::workbench::StartPage page(QStringLiteral(FLEXDYN_SOURCE_DIR) + "/samples");
    QCOMPARE(page.samplesList()->count(), t::SampleFiles().size());
    QCOMPARE(flexdyn::workbench::StartPage::Describe(t::SamplePath("dual_spin_damper.yaml")),
             QString("A prolate dual-spin spacecraft: a despun platform carrying a fast rotor (a momentum "
                     "wheel of 900 N m s along z) and a spring-mass nutation damper on the platform, set off "
                     "with a transverse rate of 0.05 rad/s (about 3 deg of nutation)."));
  }

  void addBodyAndHingeWithTheMouse() {
    auto w = NewWindow();
    QTest::mouseDClick(Viewport(w.get()), Qt::LeftButton, {}, EmptySpot(w.get()));
    QCOMPARE(w->document()->spec().bodies.size(), size_t(1));
    const QString body = QString::fromStdString(w->document()->spec().bodies[0].name);
    QCOMPARE(w->selectedItem().section, SpecSection::kBody);
    t::Drag(Viewport(w.get()), PortOf(w.get(), "inertial"), CenterOf(w.get(), body));
    QCOMPARE(w->document()->spec().hinges.size(), size_t(1));
    const flexdyn::HingeSpec& h = w->document()->spec().hinges[0];
    QCOMPARE(QString::fromStdString(h.p.body), QString("inertial"));
    QCOMPARE(QString::fromStdString(h.q.body), body);
    QCOMPARE(QString::fromStdString(flexdyn::io::HingeTypeName(h)), QString("free"));
    QCOMPARE(w->document()->undoStack()->count(), 2);
    QVERIFY(t::WaitCompiled(w->document()));
    QVERIFY(w->document()->model());
    w->document()->undoStack()->undo();
    QCOMPARE(w->topologyScene()->graph().edges.size(), 0);
  }

  void nodeDragIsOneUndoStepAndStoredInTheLayout() {
    auto w = NewWindow();
    flexdyn::Diagnostics diagnostics;
    w->document()->load(t::SamplePath("four_bar.yaml"), &diagnostics);
    const QString node = QString::fromStdString(w->document()->spec().bodies[1].name);
    const QPointF before = w->topologyScene()->findNode(node)->pos();
    const QPoint grab = CenterOf(w.get(), node) - QPoint(40, 0);
    t::Drag(Viewport(w.get()), grab, grab + QPoint(60, 90), 12);
    const QPointF after = w->topologyScene()->findNode(node)->pos();
    QVERIFY(QLineF(before, after).length() > 50);
    QCOMPARE(w->document()->undoStack()->count(), 1);
    const auto& stored = w->document()->spec().layout.node_positions.at(node.toStdString());
    QCOMPARE(QPointF(stored.x(), stored.y()), after);
    w->document()->undoStack()->undo();
    QCOMPARE(w->topologyScene()->findNode(node)->pos(), before);
  }

  void renameInPlaceUpdatesReferences() {
    auto w = NewWindow();
    flexdyn::Diagnostics diagnostics;
    w->document()->load(t::SamplePath("dual_spin_damper.yaml"), &diagnostics);
    QTest::mouseDClick(Viewport(w.get()), Qt::LeftButton, {}, CenterOf(w.get(), "platform"));
    QWidget* focus = QApplication::focusWidget();
    QVERIFY(focus);
    QTest::keyClicks(focus, "bus");
    QTest::keyClick(focus, Qt::Key_Return);
    QVERIFY(QTest::qWaitFor([&] { return w->document()->spec().bodies[0].name == "bus"; }, 2000));
    QCOMPARE(QString::fromStdString(w->document()->spec().hinges[0].q.body), QString("bus"));
    QCOMPARE(QString::fromStdString(w->document()->spec().hinges[1].p.body), QString("bus"));
    QCOMPARE(QString::fromStdString(w->document()->spec().sensors[0].point.body), QString("bus"));
    QVERIFY(w->topologyScene()->findNode("bus"));
    QVERIFY(t::WaitCompiled(w->document()));
    QVERIFY(w->document()->model());
  }

  void chainWithWheelInFewGestures() {
    auto w = NewWindow();
    int gestures = 0;
    QStringList bodies;
    for (int i = 0; i < 3; ++i) {
      QTest::mouseDClick(Viewport(w.get()), Qt::LeftButton, {}, EmptySpot(w.get(), 0));
      ++gestures;
      bodies << QString::fromStdString(w->document()->spec().bodies.back().name);
    }
    QString previous = "inertial";
    for (const QString& b : bodies) {
      t::Drag(Viewport(w.get()), PortOf(w.get(), previous), CenterOf(w.get(), b));
      ++gestures;
      previous = b;
    }
    QTest::mouseClick(Viewport(w.get()), Qt::LeftButton, {}, CenterOf(w.get(), bodies.back()) - QPoint(40, 0));
    ++gestures;
    QCOMPARE(w->selectedItem().section, SpecSection::kBody);
    QTest::keySequence(w.get(), QKeySequence("Ctrl+W"));
    ++gestures;
    QVERIFY2(gestures <= 15, qPrintable(QString("%1 gestures").arg(gestures)));
    const flexdyn::ModelSpec& spec = w->document()->spec();
    QCOMPARE(spec.bodies.size(), size_t(3));
    QCOMPARE(spec.hinges.size(), size_t(3));
    QCOMPARE(spec.wheels.size(), size_t(1));
    QCOMPARE(QString::fromStdString(spec.sensors.at(0).point.body), bodies.back());
    QVERIFY(t::WaitCompiled(w->document()));
    const std::shared_ptr<const flexdyn::Model> model = w->document()->model();
    QVERIFY2(model, qPrintable(QString::fromStdString(w->document()->diagnostics().FormatAll())));
    // Free hinge (quaternion: 7 positions + 6 speeds), two revolutes (2 + 2), wheel angle + speed.
    QCOMPARE(model->num_states(), 7 + 6 + 2 + 2 + 2);
    QCOMPARE(static_cast<int>(model->loop_hinges().size()), 0);
  }
};

FLEXDYN_WORKBENCH_TEST_MAIN(WorkbenchGraphTest)
#include "workbench_graph_test.moc"
