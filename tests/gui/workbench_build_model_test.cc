// Builds samples/dual_spin_damper.yaml's model from an empty document the way docs/user-guide.md
// tells a new user to: bodies by double-click, hinges by dragging from a node's port, names by
// in-place rename and the property form, values typed with units, the wheel from the Edit menu
// shortcut. The reference is the sample file itself: the built spec must write the same model
// text (layout aside). With FLEXDYN_DOC_IMAGES=DIR set, the steps' screenshots are written there
// (the user guide's images: docs/images/).
#include <QAction>
#include <QComboBox>
#include <QLineEdit>
#include <QToolButton>
#include <QUndoStack>

#include "app/workbench/graph_edit_controller.h"
#include "app/workbench/main_window.h"
#include "core/io/model_file.h"
#include "tests/gui/workbench_test_util.h"
#include "widgets/model_tree.h"
#include "widgets/property_form.h"
#include "widgets/topology_scene.h"

using flexdyn::io::SpecSection;
using flexdyn::workbench::MainWindow;
namespace t = flexdyn::workbench::test;

class WorkbenchBuildModelTest : public QObject {
  Q_OBJECT

 private:
  MainWindow* w_ = nullptr;

  QWidget* Viewport() { return w_->topologyView()->viewport(); }
  QPoint ToView(const QPointF& p) { return w_->topologyView()->mapFromScene(p); }
  QPoint CenterOf(const QString& node) { return ToView(w_->topologyScene()->nodeScenePosition(node)); }
  QPoint PortOf(const QString& node) { return ToView(w_->topologyScene()->portScenePosition(node)); }

  void Shot(const QString& name) {
    const QString dir = qEnvironmentVariable("FLEXDYN_DOC_IMAGES");
    if (dir.isEmpty()) return;
    w_->topologyView()->fitGraph();
    QApplication::processEvents();
    QVERIFY(w_->grab().save(dir + "/" + name + ".png"));
  }

  void SelectInTree(const QString& text) {
    QTreeWidget* tree = w_->modelTree();
    const auto items = tree->findItems(text, Qt::MatchExactly | Qt::MatchRecursive);
    QVERIFY2(!items.isEmpty(), qPrintable(text));
    tree->scrollToItem(items.front());
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, tree->visualItemRect(items.front()).center());
  }

  // Types into the form's editor of `key` (a spin box, a line edit or one vector component).
  void Type(const std::string& key, const QString& text, int component = -1) {
    QWidget* editor = w_->propertyForm()->editorFor(key);
    QVERIFY2(editor, key.c_str());
    if (component >= 0) editor = editor->findChild<QWidget*>(QString("component%1").arg(component));
    QLineEdit* line = qobject_cast<QLineEdit*>(editor) ? qobject_cast<QLineEdit*>(editor) : t::LineEditOf(editor);
    QVERIFY2(line, key.c_str());
    line->setFocus();
    line->selectAll();
    QTest::keyClicks(line, text);
    QTest::keyClick(line, Qt::Key_Return);
  }

  // Picks a choice by typing its text into the (non-editable) combo box, as a keyboard user does.
  void Choose(const std::string& key, const QString& text) {
    auto* combo = qobject_cast<QComboBox*>(w_->propertyForm()->editorFor(key));
    QVERIFY2(combo, key.c_str());
    combo->setFocus();
    QTest::keyClicks(combo, text);
    QCOMPARE(combo->currentText(), text);
  }

  void RenameNode(const QString& from, const QString& to) {
    QTest::mouseDClick(Viewport(), Qt::LeftButton, {}, CenterOf(from));
    QWidget* focus = QApplication::focusWidget();
    QVERIFY(focus);
    QTest::keyClicks(focus, to);
    QTest::keyClick(focus, Qt::Key_Return);
    QVERIFY(QTest::qWaitFor([&] { return w_->topologyScene()->findNode(to) != nullptr; }, 2000));
  }

  QPoint EmptySpot(double dx) {
    const QRectF items = w_->topologyScene()->itemsBoundingRect();
    return ToView(QPointF(items.left() + dx, items.bottom() + 120));
  }

 private slots:
  void buildDualSpinDamper() {
    MainWindow window(QString(), 0);
    w_ = &window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QApplication::setActiveWindow(&window);
    window.showStartPage(false);

    // Model name and simulation settings.
    SelectInTree("untitled");
    Type("name", "dual_spin_damper");
    SelectInTree("Simulation");
    Type("t_end", "5 min");
    Type("output_step", "100 ms");
    Type("rtol", "1e-10");
    Type("atol", "1e-12");

    // Two bodies.
    QTest::mouseDClick(Viewport(), Qt::LeftButton, {}, EmptySpot(250));
    RenameNode("body", "platform");
    Type("mass", "400 kg");
    Type("inertia.xx", "350");
    Type("inertia.yy", "350");
    Type("inertia.zz", "200");
    QTest::mouseDClick(Viewport(), Qt::LeftButton, {}, EmptySpot(550));
    RenameNode("body", "damper");
    Type("mass", "2");
    Type("inertia.xx", "1 g m^2");  // 0.001 kg m^2, as the sample has it
    Type("inertia.yy", "0.001");
    Type("inertia.zz", "0.001");
    Shot("build-1-bodies");

    // The platform floats: a free hinge from the ground.
    t::Drag(Viewport(), PortOf("inertial"), CenterOf("platform"));
    QCOMPARE(window.selectedItem().section, SpecSection::kHinge);
    Type("name", "float");
    Type("coordinates.theta1.rate", "0.05 rad/s");

    // The damper slides along x of the platform, 1 m above its centre, on a spring.
    t::Drag(Viewport(), PortOf("platform"), CenterOf("damper"));
    Type("name", "damper_track");
    Choose("type", "prismatic x");
    Type("p.position", "1 m", 2);
    Type("coordinates.x.spring.stiffness", "13.2 N/m");
    Type("coordinates.x.spring.damping", "2.06 N s/m");
    Shot("build-2-hinges");

    // The rotor: a wheel at a new sensor on the platform.
    QTest::mouseClick(Viewport(), Qt::LeftButton, {}, CenterOf("platform") - QPoint(40, 0));
    QCOMPARE(window.selectedItem().section, SpecSection::kBody);
    // The toolbar's "Add wheel to the selected body" button.
    QToolButton* add_wheel = nullptr;
    for (QToolButton* b : window.findChildren<QToolButton*>())
      if (b->defaultAction() && b->defaultAction()->shortcut() == QKeySequence("Ctrl+W")) add_wheel = b;
    QVERIFY(add_wheel);
    QTest::mouseClick(add_wheel, Qt::LeftButton);
    QCOMPARE(window.document()->spec().wheels.size(), size_t(1));
    QCOMPARE(window.selectedItem().section, SpecSection::kWheel);
    Type("name", "rotor");
    Type("spin_inertia", "150 kg m^2");
    Type("transverse_inertia", "80");
    Type("initial_speed", "6 rad/s");
    SelectInTree("wheel_mount");
    Type("name", "spin_bearing");
    window.graphEdits()->tidy();
    QVERIFY(t::WaitCompiled(window.document()));
    SelectInTree("rotor");
    Shot("build-3-wheel");

    // The model built by clicking is the sample.
    QVERIFY2(window.document()->model(),
             qPrintable(QString::fromStdString(window.document()->diagnostics().FormatAll())));
    flexdyn::ModelSpec built = window.document()->spec();
    built.layout = {};
    flexdyn::Diagnostics diagnostics;
    const flexdyn::ModelSpec sample =
        flexdyn::io::ReadModelFile(t::SamplePath("dual_spin_damper.yaml").toStdString(), &diagnostics);
    QCOMPARE(QString::fromStdString(flexdyn::io::FormatModelText(built)),
             QString::fromStdString(flexdyn::io::FormatModelText(sample)));
    qInfo("built with %d undoable edits", window.document()->undoStack()->count());
  }
};

FLEXDYN_WORKBENCH_TEST_MAIN(WorkbenchBuildModelTest)
#include "workbench_build_model_test.moc"
