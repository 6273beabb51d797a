// The workbench's property editing through real widgets: typed values with units (converted as
// the file reader converts them), invalid input flagged with the reader's own message, a held
// spin-box arrow as one undo step, delete with undo, and a diagnostic click selecting the
// offending field, and a quaternion hinge's initial attitude and rates (a non-unit quaternion
// refused). References: the model file's values (samples/dual_spin_damper.yaml,
// rigid_tumbler.yaml), the io::ParseQuantity and reader messages for the same text, and the undo
// stack's counts.
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QMenu>
#include <QMessageBox>
#include <QStyleOptionSpinBox>
#include <QUndoStack>

#include "app/workbench/main_window.h"
#include "app/workbench/file_controller.h"
#include "core/io/model_file.h"
#include "core/io/spec_fields.h"
#include "core/io/units.h"
#include "tests/gui/workbench_test_util.h"
#include "widgets/diagnostics_view.h"
#include "widgets/matrix_editor.h"
#include "widgets/model_tree.h"
#include "widgets/property_form.h"
#include "widgets/quantity_spin_box.h"
#include "widgets/topology_scene.h"

using flexdyn::io::SpecItem;
using flexdyn::io::SpecSection;
using flexdyn::widgets::QuantitySpinBox;
using flexdyn::workbench::MainWindow;
namespace t = flexdyn::workbench::test;

class WorkbenchEditTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> OpenSample(const QString& name) { return t::OpenSampleWindow(name); }

  void ClickTreeItem(MainWindow* w, const QString& text) { QVERIFY(t::ClickTreeItem(w, text)); }

  // Opens the model tree's context menu on the row `text` and triggers the action reached by
  // the texts `path` (a submenu's title, then its action). False if a text is not found.
  bool TriggerTreeMenu(MainWindow* w, const QString& text, const QStringList& path) {
    QTreeWidget* tree = w->modelTree();
    const auto items = tree->findItems(text, Qt::MatchExactly | Qt::MatchRecursive);
    if (items.isEmpty()) return false;
    tree->scrollToItem(items.front());
    bool found = false;
    QTimer::singleShot(0, [path, &found] {
      (void)QTest::qWaitFor([] { return QApplication::activePopupWidget() != nullptr; }, 3000);
      auto* top = qobject_cast<QMenu*>(QApplication::activePopupWidget());
      if (!top) return;
      QMenu* menu = top;
      for (int k = 0; k < path.size() && menu; ++k) {
        QAction* hit = nullptr;
        for (QAction* a : menu->actions())
          if (a->text() == path[k]) hit = a;
        if (!hit) break;
        if (k + 1 < path.size()) {
          menu = hit->menu();
        } else {
          hit->trigger();
          found = true;
        }
      }
      top->close();
    });
    const QPoint at = tree->visualItemRect(items.front()).center();
    QContextMenuEvent event(QContextMenuEvent::Mouse, at, tree->viewport()->mapToGlobal(at));
    QApplication::sendEvent(tree->viewport(), &event);
    return found;
  }

  QuantitySpinBox* Box(MainWindow* w, const std::string& key) {
    return qobject_cast<QuantitySpinBox*>(w->propertyForm()->editorFor(key));
  }


 private slots:
  void typedValueWithUnitIsConvertedAndUndone() {
    auto w = OpenSample("dual_spin_damper.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "damper");
    QCOMPARE(w->selectedItem(), (SpecItem{SpecSection::kBody, 1}));
    QuantitySpinBox* mass = Box(w.get(), "mass");
    QVERIFY(mass);
    QCOMPARE(mass->value(), 2.0);
    t::LineEditOf(mass)->selectAll();
    QTest::keyClicks(t::LineEditOf(mass), "2500 g");
    QTest::keyClick(t::LineEditOf(mass), Qt::Key_Return);
    QCOMPARE(w->document()->spec().bodies[1].mass, 2.5);
    QVERIFY(w->document()->isDirty());
    QCOMPARE(w->document()->undoStack()->count(), 1);
    w->document()->undoStack()->undo();
    QCOMPARE(w->document()->spec().bodies[1].mass, 2.0);
    QCOMPARE(mass->value(), 2.0);  // the editor follows the undo
    QVERIFY(!w->document()->isDirty());
    w->document()->undoStack()->redo();
    QCOMPARE(w->document()->spec().bodies[1].mass, 2.5);
    // The wheel's speed in rpm, as the file would take it.
    ClickTreeItem(w.get(), "rotor");
    QuantitySpinBox* speed = Box(w.get(), "initial_speed");
    QVERIFY(speed);
    t::LineEditOf(speed)->selectAll();
    QTest::keyClicks(t::LineEditOf(speed), "60 rpm");
    QTest::keyClick(t::LineEditOf(speed), Qt::Key_Return);
    QCOMPARE(w->document()->spec().wheels[0].initial_speed, 2 * M_PI);
  }

  void invalidInputShowsTheReadersMessage() {
    auto w = OpenSample("dual_spin_damper.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "platform");
    QuantitySpinBox* mass = Box(w.get(), "mass");
    QSignalSpy errors(w->propertyForm(), &flexdyn::widgets::PropertyForm::inputError);
    t::LineEditOf(mass)->selectAll();
    QTest::keyClicks(t::LineEditOf(mass), "3 N");
    QVERIFY(!errors.isEmpty());
    double v = 0;
    std::string error, hint;
    QVERIFY(!flexdyn::io::ParseQuantity("3 N", flexdyn::io::kMass, &v, &error, &hint));
    QCOMPARE(errors.last().at(0).toString(), QString::fromStdString(error + " (" + hint + ")"));
    QTest::keyClick(t::LineEditOf(mass), Qt::Key_Return);
    QCOMPARE(w->document()->spec().bodies[0].mass, 400.0);  // not applied
    QCOMPARE(w->document()->undoStack()->count(), 0);
    // A value the reader would reject by range (mass > 0).
    t::LineEditOf(mass)->selectAll();
    QTest::keyClicks(t::LineEditOf(mass), "-1 kg");
    QVERIFY(errors.last().at(0).toString().contains("must be > 0"));
  }

  void heldSpinBoxArrowIsOneUndoStep() {
    auto w = OpenSample("dual_spin_damper.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "platform");
    QuantitySpinBox* mass = Box(w.get(), "mass");
    QStyleOptionSpinBox option;
    option.initFrom(mass);
    option.subControls = QStyle::SC_SpinBoxUp;
    const QRect up = mass->style()->subControlRect(QStyle::CC_SpinBox, &option, QStyle::SC_SpinBoxUp, mass);
    QTest::mousePress(mass, Qt::LeftButton, {}, up.center());
    QTest::qWait(900);  // the arrow auto-repeats while held
    QTest::mouseRelease(mass, Qt::LeftButton, {}, up.center());
    const double after = w->document()->spec().bodies[0].mass;
    QVERIFY2(after > 400.0 + 10.0, qPrintable(QString("mass %1: too few repeats").arg(after)));
    QCOMPARE(w->document()->undoStack()->count(), 1);
    w->document()->undoStack()->undo();
    QCOMPARE(w->document()->spec().bodies[0].mass, 400.0);
    // A second press is a second step.
    QTest::mouseClick(mass, Qt::LeftButton, {}, up.center());
    QCOMPARE(w->document()->undoStack()->count(), 1);  // the undone one was replaced
    QTest::mouseClick(mass, Qt::LeftButton, {}, up.center());
    QCOMPARE(w->document()->undoStack()->count(), 2);
  }

  void deleteBodyWithDependentsAndUndo() {
    auto w = OpenSample("dual_spin_damper.yaml");
    QVERIFY(w);
    const std::string before = flexdyn::io::FormatModelText(w->document()->spec());
    ClickTreeItem(w.get(), "platform");
    t::AnswerNextMessageBox(QMessageBox::Yes);
    w->modelTree()->setFocus();
    QTest::keyClick(w->modelTree(), Qt::Key_Delete);
    const flexdyn::ModelSpec& spec = w->document()->spec();
    QCOMPARE(spec.bodies.size(), size_t(1));  // the damper stays
    QCOMPARE(spec.hinges.size(), size_t(0));  // both hinges named the platform
    QCOMPARE(spec.sensors.size(), size_t(0));
    QCOMPARE(spec.wheels.size(), size_t(0));  // the rotor sat at the platform's sensor
    QCOMPARE(w->topologyScene()->graph().nodes.size(), 2);
    QVERIFY(t::WaitCompiled(w->document()));
    QVERIFY(w->document()->hasErrors());  // the damper floats unconnected
    w->document()->undoStack()->undo();
    QCOMPARE(flexdyn::io::FormatModelText(w->document()->spec()), before);
    QVERIFY(t::WaitCompiled(w->document()));
    QVERIFY(!w->document()->hasErrors());
  }

  // The model tree's context menu: add a 3-D shape to a body, edit it, undo.
  void treeContextMenuAddsAShape() {
    auto w = OpenSample("dual_spin_damper.yaml");
    QVERIFY(w);
    QTreeWidget* tree = w->modelTree();
    const auto items = tree->findItems("damper", Qt::MatchExactly | Qt::MatchRecursive);
    QVERIFY(!items.isEmpty());
    QTimer::singleShot(0, [] {
      if (!QTest::qWaitFor([] { return QApplication::activePopupWidget() != nullptr; }, 3000))
        qWarning("no context menu within 3 s");  // the shape count check below fails then
      auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
      if (!menu) return;
      for (QAction* a : menu->actions())
        if (a->text() == "Add 3-D shape") a->trigger();
      menu->close();
    });
    const QPoint at = tree->visualItemRect(items.front()).center();
    QContextMenuEvent event(QContextMenuEvent::Mouse, at, tree->viewport()->mapToGlobal(at));
    QApplication::sendEvent(tree->viewport(), &event);
    QCOMPARE(w->document()->spec().bodies[1].geometry.size(), size_t(1));
    QCOMPARE(w->selectedItem().section, SpecSection::kGeometry);
    auto* radius_box = Box(w.get(), "opacity");
    QVERIFY(radius_box);
    t::LineEditOf(radius_box)->selectAll();
    QTest::keyClicks(t::LineEditOf(radius_box), "0.5");
    QTest::keyClick(t::LineEditOf(radius_box), Qt::Key_Return);
    QCOMPARE(w->document()->spec().bodies[1].geometry[0].opacity, 0.5);
    w->document()->undoStack()->undo();
    w->document()->undoStack()->undo();
    QVERIFY(w->document()->spec().bodies[1].geometry.empty());
  }

  // Issue 10 section 3: a controller block's form. The PID block of the slew sample is listed
  // under its controller; kp typed with the keyboard is one undo step, survives save and reopen.
  void pidBlockKpTypedUndoneSavedAndReopened() {
    auto w = OpenSample("three_axis_slew.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "pid");
    QCOMPARE(w->selectedItem().section, SpecSection::kControllerBlock);
    const auto [c, b] = flexdyn::io::ControllerBlockOf(w->document()->spec(), w->selectedItem().index);
    QCOMPARE(w->document()->spec().controllers[c].blocks[b].name, std::string("pid"));
    QuantitySpinBox* kp = Box(w.get(), "kp");
    QVERIFY(kp);
    QCOMPARE(kp->value(), 3.5);
    QVERIFY(!w->propertyForm()->editorFor("gain"));  // only the PID's keys
    QVERIFY(w->propertyForm()->editorFor("limits"));
    auto pid = [&] { return w->document()->spec().controllers[c].blocks[b].pid; };
    t::LineEditOf(kp)->selectAll();
    QTest::keyClicks(t::LineEditOf(kp), "4.25");
    QTest::keyClick(t::LineEditOf(kp), Qt::Key_Return);
    QCOMPARE(pid().kp, 4.25);
    QCOMPARE(w->document()->undoStack()->count(), 1);
    w->document()->undoStack()->undo();
    QCOMPARE(pid().kp, 3.5);
    QCOMPARE(kp->value(), 3.5);
    w->document()->undoStack()->redo();
    QCOMPARE(pid().kp, 4.25);
    // Limits as text in the file's syntax: bad text is refused with the reader's message.
    auto* limits = qobject_cast<QLineEdit*>(w->propertyForm()->editorFor("limits"));
    QVERIFY(limits);
    QSignalSpy errors(w->propertyForm(), &flexdyn::widgets::PropertyForm::inputError);
    limits->selectAll();
    limits->setFocus();
    QTest::keyClicks(limits, "[1]");
    QTest::keyClick(limits, Qt::Key_Return);
    QVERIFY(!errors.isEmpty());
    QVERIFY2(errors.last().first().toString().startsWith("expected [lower, upper], got 1 values"),
             qPrintable(errors.last().first().toString()));
    QCOMPARE(w->document()->undoStack()->count(), 1);
    limits->selectAll();
    QTest::keyClicks(limits, "[-0.2, inf]");
    QTest::keyClick(limits, Qt::Key_Return);
    QCOMPARE(pid().output_max, flexdyn::control::kInfinity);
    QCOMPARE(pid().output_min, -0.2);
    QCOMPARE(w->document()->undoStack()->count(), 2);
    QApplication::processEvents();
    QVERIFY(w->propertyForm()->grab().save(t::ScratchDir("screenshots-blocks") + "/pid_block_form.png"));
    // Save, reopen: the values are in the file.
    const QString path = t::ScratchDir("block-edit") + "/slew_edited.yaml";
    QVERIFY(w->files()->saveTo(path));
    flexdyn::Diagnostics d;
    const flexdyn::ModelSpec back = flexdyn::io::ReadModelFile(path.toStdString(), &d);
    QVERIFY2(!d.has_errors(), d.FormatAll().c_str());
    QCOMPARE(back.controllers[c].blocks[b].pid.kp, 4.25);
    QCOMPARE(back.controllers[c].blocks[b].pid.output_min, -0.2);
    auto reopened = std::make_unique<MainWindow>(QString(), 0);
    QVERIFY(reopened->document()->load(path, &d));
    QCOMPARE(reopened->document()->spec().controllers[c].blocks[b].pid.kp, 4.25);
  }

  // Issue 10, controllers from the GUI: the tree's context menu adds a block of a chosen type
  // to a controller, changes a block's type (also from the form's type box) and adds a
  // controller; each is one undo step, and the result survives save and reopen.
  void treeMenuAddsBlocksChangesTypesAddsControllers() {
    auto w = OpenSample("three_axis_slew.yaml");
    QVERIFY(w);
    flexdyn::workbench::Document* doc = w->document();
    QUndoStack* undo = doc->undoStack();
    auto blocks = [&] { return doc->spec().controllers[0].blocks; };
    auto tree_has = [&](const QString& text) {
      return !w->modelTree()->findItems(text, Qt::MatchExactly | Qt::MatchRecursive).isEmpty();
    };
    const size_t n0 = blocks().size();
    QVERIFY(TriggerTreeMenu(w.get(), "acs", {"Add block", "saturation"}));
    QCOMPARE(blocks().size(), n0 + 1);
    QCOMPARE(blocks().back().name, std::string("saturation"));
    QCOMPARE(blocks().back().type, flexdyn::control::BlockType::kSaturation);
    QVERIFY(tree_has("saturation"));
    QCOMPARE(w->selectedItem().section, SpecSection::kControllerBlock);
    QCOMPARE(w->selectedItem().index, flexdyn::io::ControllerBlockIndex(doc->spec(), 0, static_cast<int>(n0)));
    QVERIFY(w->propertyForm()->editorFor("limits"));
    QCOMPARE(undo->count(), 1);
    QVERIFY(t::WaitCompiled(doc));
    QVERIFY(doc->hasErrors());  // "saturation block 'saturation' has no input" until wired
    undo->undo();
    QCOMPARE(blocks().size(), n0);
    QVERIFY(!tree_has("saturation"));
    undo->redo();
    QCOMPARE(blocks().size(), n0 + 1);
    QVERIFY(tree_has("saturation"));

    // The PID becomes a saturation from the menu: name and input stay; undo brings kp back.
    QVERIFY(TriggerTreeMenu(w.get(), "pid", {"Change type", "saturation"}));
    const size_t b = 4;  // acs.pid in the sample
    QCOMPARE(blocks()[b].name, std::string("pid"));
    QCOMPARE(blocks()[b].type, flexdyn::control::BlockType::kSaturation);
    QCOMPARE(blocks()[b].inputs.front().name, std::string("error"));
    QCOMPARE(undo->count(), 2);
    QVERIFY(t::WaitCompiled(doc));
    undo->undo();
    QCOMPARE(blocks()[b].type, flexdyn::control::BlockType::kPid);
    QCOMPARE(blocks()[b].pid.kp, 3.5);
    // The same from the form's type box.
    ClickTreeItem(w.get(), "pid");
    auto* type = qobject_cast<QComboBox*>(w->propertyForm()->editorFor("type"));
    QVERIFY(type);
    QVERIFY(type->isEnabled());
    const int k = type->findText("transfer_function");
    QVERIFY(k >= 0);
    type->setCurrentIndex(k);
    emit type->activated(k);
    QCOMPARE(blocks()[b].type, flexdyn::control::BlockType::kTransferFunction);
    QCOMPARE(undo->count(), 2);  // replaced the undone change
    QApplication::processEvents();  // the form rebuilds for the new type's keys
    QVERIFY(w->propertyForm()->editorFor("denominator"));
    undo->undo();
    QCOMPARE(blocks()[b].type, flexdyn::control::BlockType::kPid);
    QCOMPARE(blocks()[b].pid.kp, 3.5);

    // A controller from the Controllers group.
    QVERIFY(TriggerTreeMenu(w.get(), "Controllers", {"Add controller"}));
    QCOMPARE(doc->spec().controllers.size(), size_t(2));
    QCOMPARE(doc->spec().controllers[1].name, std::string("controller"));
    QCOMPARE(w->selectedItem(), (SpecItem{SpecSection::kController, 1}));
    QVERIFY(TriggerTreeMenu(w.get(), "controller", {"Add block", "constant"}));
    QCOMPARE(doc->spec().controllers[1].blocks.size(), size_t(1));
    QCOMPARE(undo->count(), 3);

    // Save, reopen: equal.
    const QString path = t::ScratchDir("controller-edit") + "/slew_controllers.yaml";
    QVERIFY(w->files()->saveTo(path));
    flexdyn::Diagnostics d;
    auto reopened = std::make_unique<MainWindow>(QString(), 0);
    QVERIFY(reopened->document()->load(path, &d));
    QVERIFY2(!d.has_errors(), d.FormatAll().c_str());
    QCOMPARE(flexdyn::io::FormatModelText(reopened->document()->spec()), flexdyn::io::FormatModelText(doc->spec()));
  }

  // The matrix editor of a modal matrix: one entry edited is one undo step.
  void matrixEditorEditIsOneUndoStep() {
    auto w = OpenSample("hub_appendage.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "boom");
    QWidget* field = w->propertyForm()->editorFor("flexible.stiffness");
    QVERIFY(field);
    const double k00 = w->document()->spec().bodies[1].flexible->stiffness(0, 0);
    QTest::mouseClick(field->findChild<QPushButton*>("editTable"), Qt::LeftButton);
    auto* editor = w->propertyForm()->findChild<flexdyn::widgets::MatrixEditor*>();
    QVERIFY(editor);
    QVERIFY(editor->isVisible());
    QCOMPARE(editor->table()->rowCount(), 6);
    editor->table()->item(0, 0)->setText("100");
    editor->table()->item(1, 1)->setText("3 kg");  // not a stiffness entry: refused
    QVERIFY(!editor->isValid());
    editor->table()->item(1, 1)->setText("200");
    QVERIFY(editor->isValid());
    editor->accept();
    const Eigen::MatrixXd& k = w->document()->spec().bodies[1].flexible->stiffness;
    QCOMPARE(k(0, 0), 100.0);
    QCOMPARE(k(1, 1), 200.0);
    QCOMPARE(w->document()->undoStack()->count(), 1);
    w->document()->undoStack()->undo();
    QCOMPARE(w->document()->spec().bodies[1].flexible->stiffness(0, 0), k00);
  }

  // A side file typed into the FE data's path box is read and checked by the reader; a bad one
  // shows the reader's message and changes nothing.
  void badSideFileShowsTheReadersMessageAndChangesNothing() {
    auto w = OpenSample("hub_appendage.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "boom");
    const std::string key = "flexible.finite_element.nodes";
    QWidget* field = w->propertyForm()->editorFor(key);
    QVERIFY(field);
    auto* path = field->findChild<QLineEdit*>("path");
    QVERIFY(path);
    const std::string before = flexdyn::io::FormatModelText(w->document()->spec());
    QSignalSpy errors(w->propertyForm(), &flexdyn::widgets::PropertyForm::inputError);
    for (const QString& bad : {QString("data/appendage_boom/missing.txt"), QString("data/appendage_boom/mass.txt")}) {
      const flexdyn::io::FieldDescriptor* f = flexdyn::io::FindField(SpecSection::kBody, key);
      flexdyn::io::FieldValue v;
      std::string reader_error, hint;
      QVERIFY(!f->load_file(w->document()->spec(), 1, bad.toStdString(), &v, &reader_error, &hint));
      path->setFocus();
      path->selectAll();
      QTest::keyClicks(path, bad);
      QTest::keyClick(path, Qt::Key_Return);
      QVERIFY(!errors.isEmpty());
      QVERIFY2(errors.last().first().toString().startsWith(QString::fromStdString(reader_error)),
               qPrintable(errors.last().first().toString()));
      QVERIFY(field->findChild<QLabel*>("fileStatus")->text().startsWith(QString::fromStdString(reader_error)));
      QCOMPARE(w->document()->undoStack()->count(), 0);
      QCOMPARE(flexdyn::io::FormatModelText(w->document()->spec()), before);
    }
    // The sample's own file is fine and equal to what is there: nothing to apply.
    path->selectAll();
    QTest::keyClicks(path, "data/appendage_boom/nodes.txt");
    QTest::keyClick(path, Qt::Key_Return);
    QVERIFY(errors.last().first().toString().isEmpty());
    QCOMPARE(w->document()->undoStack()->count(), 0);
    QApplication::processEvents();
    QVERIFY(w->propertyForm()->grab().save(t::ScratchDir("screenshots-fe") + "/fe_body_form.png"));
  }

  // A hinge with three free rotations (quaternion attitude): initial_attitude typed as a
  // quaternion (a non-unit one refused with the reader's message), R_PQ and the angles shown
  // converted, initial_rates w_PQ_Q typed; each edit replaces theta1..3 initial / rate and is one
  // undo step that restores them; the file saved and read back holds the values.
  // References: samples/rigid_tumbler.yaml (theta rates 0.05, 0.6, 0.02 rad/s at zero attitude,
  // sequence 123, so w_PQ_Q = theta_dot), a 30 deg rotation about x as [cos 15, sin 15, 0, 0].
  void quaternionHingeAttitudeAndRates() {
    auto w = OpenSample("rigid_tumbler.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "orbit");
    QCOMPARE(w->selectedItem(), (SpecItem{SpecSection::kHinge, 0}));
    flexdyn::widgets::PropertyForm* form = w->propertyForm();
    auto hinge = [&]() -> const flexdyn::HingeSpec& { return w->document()->spec().hinges[0]; };
    auto* quaternion = qobject_cast<QLineEdit*>(form->editorFor("initial_attitude"));
    auto* matrix = qobject_cast<QLineEdit*>(form->editorFor("initial_attitude.matrix"));
    QWidget* angles = form->editorFor("initial_attitude.angles");
    QWidget* rates = form->editorFor("initial_rates");
    QVERIFY(quaternion && matrix && angles && rates);
    QCOMPARE(quaternion->text(), QString());  // not given: the start is theta1..3 initial
    QVERIFY(quaternion->isEnabled());
    QVERIFY(matrix->isReadOnly() && !angles->isEnabled());  // converted, read-only
    QCOMPARE(matrix->text(), QString("[[1, 0, 0], [0, 1, 0], [0, 0, 1]]"));
    auto component = [](QWidget* vector, int k) {
      return vector->findChild<QuantitySpinBox*>(QString("component%1").arg(k));
    };
    QCOMPARE(component(rates, 0)->value(), 0.05);  // the theta rates, as w_PQ_Q
    QCOMPARE(component(rates, 1)->value(), 0.6);
    QCOMPARE(component(rates, 2)->value(), 0.02);
    QVERIFY(form->editorFor("coordinates.theta1.initial"));
    QVERIFY(form->editorFor("coordinates.theta2.rate"));

    // A non-unit quaternion: refused with the reader's words, nothing changes.
    flexdyn::ModelSpec probe = w->document()->spec();
    probe.hinges[0].initial_quaternion = Eigen::Vector4d(1, 1, 0, 0);
    flexdyn::Diagnostics reader;
    (void)flexdyn::io::ReadModelText(flexdyn::io::FormatModelText(probe), "probe.yaml", &reader);
    QString reader_message;
    for (const flexdyn::Diagnostic& d : reader.items())
      if (d.severity == flexdyn::Severity::kError && reader_message.isEmpty())
        reader_message = QString::fromStdString(d.message + " (" + d.hint + ")");
    QVERIFY(reader_message.startsWith("quaternion [w, x, y, z] has norm 1.41421"));
    QSignalSpy errors(form, &flexdyn::widgets::PropertyForm::inputError);
    quaternion->setFocus();
    quaternion->selectAll();
    QTest::keyClicks(quaternion, "[1, 1, 0, 0]");
    QTest::keyClick(quaternion, Qt::Key_Return);
    QVERIFY(!errors.isEmpty());
    QCOMPARE(errors.last().at(0).toString(), reader_message);
    QVERIFY(quaternion->styleSheet().contains("#ffd6d6"));  // marked red
    QCOMPARE(quaternion->toolTip(), reader_message);
    QVERIFY(!hinge().initial_quaternion);
    QCOMPARE(w->document()->undoStack()->count(), 0);
    QApplication::processEvents();
    QVERIFY(w->grab().save(t::ScratchDir("screenshots-attitude-refused") + "/non_unit_quaternion.png"));

    // A unit quaternion: 30 deg about x.
    const double c = std::cos(M_PI / 12), s = std::sin(M_PI / 12);
    quaternion->selectAll();
    QTest::keyClicks(quaternion, QString("[%1, %2, 0, 0]").arg(c, 0, 'g', 17).arg(s, 0, 'g', 17));
    QTest::keyClick(quaternion, Qt::Key_Return);
    QVERIFY(hinge().initial_quaternion);
    QVERIFY((*hinge().initial_quaternion - Eigen::Vector4d(c, s, 0, 0)).norm() < 1e-15);
    QCOMPARE(w->document()->undoStack()->count(), 1);
    for (int k = 0; k < 3; ++k) QCOMPARE(hinge().coordinates[k].initial, 0.0);
    QTRY_VERIFY(!form->editorFor("coordinates.theta1.initial"));  // replaced: the rows go
    matrix = qobject_cast<QLineEdit*>(form->editorFor("initial_attitude.matrix"));
    angles = form->editorFor("initial_attitude.angles");
    rates = form->editorFor("initial_rates");
    QVERIFY(matrix && angles && rates);
    QCOMPARE(matrix->text(), QString("[[1, 0, 0], [0, 0.866025, -0.5], [0, 0.5, 0.866025]]"));
    QVERIFY(std::abs(component(angles, 0)->value() - M_PI / 6) < 1e-12);
    QVERIFY(std::abs(component(angles, 1)->value()) < 1e-12);
    QVERIFY(std::abs(component(angles, 2)->value()) < 1e-12);

    // Rates: w_y typed; theta1..3 rate replaced.
    QuantitySpinBox* wy = component(rates, 1);
    t::LineEditOf(wy)->selectAll();
    QTest::keyClicks(t::LineEditOf(wy), "0.3 rad/s");
    QTest::keyClick(t::LineEditOf(wy), Qt::Key_Return);
    QVERIFY(hinge().initial_rates_Q);
    QCOMPARE(*hinge().initial_rates_Q, Eigen::Vector3d(0.05, 0.3, 0.02));
    for (int k = 0; k < 3; ++k) QCOMPARE(hinge().coordinates[k].rate, 0.0);
    QCOMPARE(w->document()->undoStack()->count(), 2);
    QTRY_VERIFY(!form->editorFor("coordinates.theta2.rate"));
    QVERIFY(t::WaitCompiled(w->document()));
    QVERIFY2(!w->document()->hasErrors(), w->document()->diagnostics().FormatAll().c_str());
    QApplication::processEvents();
    QVERIFY(form->grab().save(t::ScratchDir("screenshots-attitude") + "/quaternion_hinge_form.png"));

    // Undo restores the theta rates; undo again the Euler start; redo both.
    w->document()->undoStack()->undo();
    QVERIFY(!hinge().initial_rates_Q);
    QCOMPARE(hinge().coordinates[1].rate, 0.6);
    QTRY_VERIFY(form->editorFor("coordinates.theta2.rate"));
    QCOMPARE(component(form->editorFor("initial_rates"), 1)->value(), 0.6);
    w->document()->undoStack()->undo();
    QVERIFY(!hinge().initial_quaternion);
    QCOMPARE(qobject_cast<QLineEdit*>(form->editorFor("initial_attitude"))->text(), QString());
    QVERIFY(!w->document()->isDirty());
    w->document()->undoStack()->redo();
    w->document()->undoStack()->redo();
    QVERIFY(hinge().initial_quaternion && hinge().initial_rates_Q);

    // Saved and read back: the file holds initial_attitude and initial_rates, no theta values.
    const QString path = t::ScratchDir("attitude-edit") + "/tumbler_edited.yaml";
    QVERIFY(w->files()->saveTo(path));
    flexdyn::Diagnostics d;
    const flexdyn::ModelSpec back = flexdyn::io::ReadModelFile(path.toStdString(), &d);
    QVERIFY2(!d.has_errors(), d.FormatAll().c_str());
    QVERIFY(back.hinges[0].initial_quaternion && back.hinges[0].initial_rates_Q);
    QVERIFY((*back.hinges[0].initial_quaternion - *hinge().initial_quaternion).norm() < 1e-15);
    QCOMPARE(*back.hinges[0].initial_rates_Q, Eigen::Vector3d(0.05, 0.3, 0.02));
    auto reopened = std::make_unique<MainWindow>(QString(), 0);
    QVERIFY(reopened->document()->load(path, &d));
    reopened->select({SpecSection::kHinge, 0});
    auto* shown = qobject_cast<QLineEdit*>(reopened->propertyForm()->editorFor("initial_attitude"));
    QVERIFY(shown);
    QCOMPARE(shown->text(), qobject_cast<QLineEdit*>(form->editorFor("initial_attitude"))->text());
    QVERIFY2(shown->text().startsWith("[0.96592582628906"), qPrintable(shown->text()));

    // Cleared: back to Euler angles at the same attitude (theta1 = 30 deg), one more undo step.
    quaternion = qobject_cast<QLineEdit*>(form->editorFor("initial_attitude"));
    quaternion->setFocus();
    quaternion->selectAll();
    QTest::keyClick(quaternion, Qt::Key_Delete);
    QTest::keyClick(quaternion, Qt::Key_Return);
    QVERIFY(!hinge().initial_quaternion);
    QVERIFY(std::abs(hinge().coordinates[0].initial - M_PI / 6) < 1e-12);
    QCOMPARE(w->document()->undoStack()->count(), 3);
  }

  void diagnosticClickSelectsTheField() {
    auto w = OpenSample("dual_spin_damper.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "damper");
    // An unrealizable inertia (triangle inequality broken) typed into the form.
    QuantitySpinBox* jzz = Box(w.get(), "inertia.zz");
    QVERIFY(jzz);
    t::LineEditOf(jzz)->selectAll();
    QTest::keyClicks(t::LineEditOf(jzz), "0.5");
    QTest::keyClick(t::LineEditOf(jzz), Qt::Key_Return);
    QVERIFY(t::WaitCompiled(w->document()));
    QVERIFY(w->document()->hasErrors());
    for (const auto& node : w->topologyScene()->graph().nodes)  // the graph marks the body
      QCOMPARE(node.has_error, node.name == "damper");
    ClickTreeItem(w.get(), "platform");  // look elsewhere first
    flexdyn::widgets::DiagnosticsView* view = w->diagnosticsView();
    QTreeWidgetItem* error = nullptr;
    for (int i = 0; i < view->topLevelItemCount(); ++i)
      if (view->topLevelItem(i)->text(1).startsWith("bodies[damper]")) error = view->topLevelItem(i);
    QVERIFY2(error, "no diagnostic names bodies[damper]");
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->visualItemRect(error).center());
    QCOMPARE(w->selectedItem(), (SpecItem{SpecSection::kBody, 1}));
    QCOMPARE(w->modelTree()->selectedItems().front()->text(0), QString("damper"));
    QWidget* focused = QApplication::focusWidget();
    QVERIFY(focused);
    QVERIFY(w->propertyForm()->editorFor("inertia.xx")->isAncestorOf(focused) ||
            w->propertyForm()->editorFor("inertia.xx") == focused);
    w->topologyView()->fitGraph();
    QApplication::processEvents();
    QVERIFY(w->grab().save(t::ScratchDir("screenshots-edit") + "/diagnostic_selected.png"));
  }
};

FLEXDYN_WORKBENCH_TEST_MAIN(WorkbenchEditTest)
#include "workbench_edit_test.moc"
