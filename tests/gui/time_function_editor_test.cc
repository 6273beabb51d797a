// The function-of-time editor in the workbench's property form, driven by real widgets: a
// prescribed sinusoid's amplitude typed with a unit, a wheel torque made inconsistent, a type
// switched in the combo box, a polynomial typed as a list, a held arrow as one undo step, a
// table's after_end choice (undo, save and reopen), and the load components. References: the
// model file's values (samples/gimballed_antenna.yaml, reaction_wheel_bus.yaml,
// hub_appendage_loads.yaml), the core's evaluators (TimeFunction, LoadFunction) at the preview's
// own sample times, the compiler's warning, and the constructors' messages.
#include <QAbstractItemView>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QStyleOptionSpinBox>
#include <QUndoStack>
#include <qwt_plot_curve.h>
#include <stdexcept>

#include "app/workbench/file_controller.h"
#include "app/workbench/main_window.h"
#include "core/io/model_file.h"
#include "core/io/units.h"
#include "core/model/load_function.h"
#include "core/model/time_function.h"
#include "tests/gui/workbench_test_util.h"
#include "widgets/model_tree.h"
#include "widgets/property_form.h"
#include "widgets/quantity_spin_box.h"
#include "widgets/time_function_editor.h"
#include "widgets/time_history_plot.h"

using flexdyn::LoadFunction;
using flexdyn::LoadFunctionSpec;
using flexdyn::TimeFunction;
using flexdyn::TimeFunctionSpec;
using flexdyn::io::SpecItem;
using flexdyn::io::SpecSection;
using flexdyn::widgets::QuantitySpinBox;
using flexdyn::widgets::TimeFunctionEditor;
using flexdyn::workbench::MainWindow;
namespace t = flexdyn::workbench::test;

namespace {

constexpr double kDeg = M_PI / 180.0;

// The preview's samples, each equal to the core's value at the sample's time.
template <typename Eval>
void ExpectPreviewIsTheCoreFunction(TimeFunctionEditor* editor, double t_end, Eval value) {
  QVERIFY(editor->previewMessage().isEmpty());
  QVERIFY(editor->preview()->isVisible());
  QwtPlotCurve* curve = editor->preview()->seriesCurve(0);
  QVERIFY(curve);
  QVERIFY(curve->dataSize() >= 400);
  QCOMPARE(curve->sample(0).x(), 0.0);
  QCOMPARE(curve->sample(static_cast<int>(curve->dataSize()) - 1).x(), t_end);
  for (size_t i = 0; i < curve->dataSize(); ++i) {
    const QPointF p = curve->sample(static_cast<int>(i));
    if (p.y() != value(p.x()))
      QFAIL(qPrintable(QString("sample %1 at t = %2: %3, the core says %4")
                           .arg(i).arg(p.x(), 0, 'g', 17).arg(p.y(), 0, 'g', 17)
                           .arg(value(p.x()), 0, 'g', 17)));
  }
}

std::string LoadFunctionMessage(const LoadFunctionSpec& spec) {
  try {
    LoadFunction f(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

class TimeFunctionEditorTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> OpenSample(const QString& name) {
    return t::OpenSampleWindow(name, QSize(1400, 1000));
  }

  void ClickTreeItem(MainWindow* w, const QString& text) { QVERIFY(t::ClickTreeItem(w, text)); }

  // A new form shows its rows from the event loop (a layout shows added widgets queued).
  TimeFunctionEditor* Editor(MainWindow* w, const std::string& key) {
    auto* editor = qobject_cast<TimeFunctionEditor*>(w->propertyForm()->editorFor(key));
    if (editor && !QTest::qWaitFor([editor] { return editor->isVisible(); }, 3000)) return nullptr;
    return editor;
  }

  // Brings a widget inside the properties dock's scroll area into view, once the layouts have
  // placed it (new rows are laid out from the event loop).
  void ShowInScrollArea(QWidget* widget) {
    QTest::qWait(20);
    for (QWidget* p = widget->parentWidget(); p; p = p->parentWidget())
      if (auto* area = qobject_cast<QScrollArea*>(p)) {
        area->ensureWidgetVisible(widget, 10, 10);
        return;
      }
  }

  void TypeInto(QuantitySpinBox* box, const QString& text) {
    ShowInScrollArea(box);
    t::LineEditOf(box)->selectAll();
    QTest::keyClicks(t::LineEditOf(box), text);
    QTest::keyClick(t::LineEditOf(box), Qt::Key_Return);
  }

  // Picks `text` in a combo box's popup list with the keyboard (the popup ignores a mouse
  // release that follows its opening within the double-click interval).
  void ChooseInCombo(QComboBox* combo, const QString& text) {
    ShowInScrollArea(combo);
    const int row = combo->findText(text);
    QVERIFY(row >= 0);
    combo->showPopup();
    QAbstractItemView* view = combo->view();
    QVERIFY(QTest::qWaitForWindowExposed(view->window()));
    view->setCurrentIndex(view->model()->index(row, 0));
    QTest::keyClick(view, Qt::Key_Return);
    QTRY_VERIFY(!view->isVisible());
  }

  void SavePicture(QWidget* widget, const QString& name) {
    QTest::qWait(50);  // the layouts settle (rows shown, hidden plot's space given back)
    const QString dir = t::ScratchDir("time_function_editor_" + name);
    QVERIFY(widget->grab().save(dir + "/" + name + ".png"));
  }


 private slots:
  void prescribedAmplitudeTypedWithUnitAndUndone() {
    auto w = OpenSample("gimballed_antenna.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "elevation");
    QCOMPARE(w->selectedItem(), (SpecItem{SpecSection::kHinge, 2}));
    TimeFunctionEditor* editor = Editor(w.get(), "coordinates.theta1.prescribed");
    QVERIFY(editor);
    QCOMPARE(editor->typeBox()->currentText(), QString("sinusoid"));
    QCOMPARE(editor->timeSpan(), 60.0);  // the model's t_end
    QuantitySpinBox* amplitude = editor->parameterBox("amplitude");
    QVERIFY(amplitude);
    QCOMPARE(amplitude->value(), 20 * kDeg);
    QCOMPARE(editor->parameterBox("frequency")->value(), 0.1 * M_PI);  // 0.05 Hz in rad/s
    const TimeFunctionSpec& prescribed = w->document()->spec().hinges[2].coordinates[0].prescribed;
    ExpectPreviewIsTheCoreFunction(editor, 60.0, [&](double t) { return TimeFunction(prescribed).Value(t); });
    SavePicture(editor, "prescribed_sinusoid");
    SavePicture(w->propertyForm(), "hinge_form");
    ShowInScrollArea(editor->preview());
    SavePicture(w.get(), "window");

    TypeInto(amplitude, "5 deg");
    const TimeFunctionSpec& edited = w->document()->spec().hinges[2].coordinates[0].prescribed;
    QCOMPARE(edited.amplitude, 5 * kDeg);
    double reader = 0;
    std::string error, hint;
    QVERIFY(flexdyn::io::ParseQuantity("5 deg", flexdyn::io::kAngle, &reader, &error, &hint));
    QVERIFY2(edited.amplitude == reader, qPrintable(QString("%1 vs the reader's %2").arg(edited.amplitude, 0, 'g', 17).arg(reader, 0, 'g', 17)));
    QCOMPARE(edited.frequency, 0.1 * M_PI);  // the other parameters are untouched
    QCOMPARE(w->document()->undoStack()->count(), 1);
    ExpectPreviewIsTheCoreFunction(editor, 60.0, [&](double t) { return TimeFunction(edited).Value(t); });
    QVERIFY(editor->preview()->axisInterval(QwtPlot::yLeft).maxValue() < 10 * kDeg);  // rescaled

    w->document()->undoStack()->undo();
    const TimeFunctionSpec& undone = w->document()->spec().hinges[2].coordinates[0].prescribed;
    QCOMPARE(undone.amplitude, 20 * kDeg);
    QCOMPARE(Editor(w.get(), "coordinates.theta1.prescribed"), editor);  // refreshed in place
    QCOMPARE(editor->parameterBox("amplitude"), amplitude);
    QCOMPARE(amplitude->value(), 20 * kDeg);
    ExpectPreviewIsTheCoreFunction(editor, 60.0, [&](double t) { return TimeFunction(undone).Value(t); });
    QVERIFY(!w->document()->isDirty());
  }

  void inconsistentPulseShowsTheCoresMessage() {
    auto w = OpenSample("reaction_wheel_bus.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "rw3");
    TimeFunctionEditor* editor = Editor(w.get(), "torque");
    QVERIFY(editor);
    QCOMPARE(editor->typeBox()->currentText(), QString("pulse_train"));
    QSignalSpy errors(w->propertyForm(), &flexdyn::widgets::PropertyForm::inputError);
    // Width 50 s > period 40 s: the reader and LoadFunction reject it; the editor shows why.
    TypeInto(editor->parameterBox("width"), "50 s");
    const LoadFunctionSpec& torque = w->document()->spec().wheels[2].torque;
    QCOMPARE(torque.width, 50.0);
    const std::string message = LoadFunctionMessage(torque);
    QVERIFY(!message.empty());
    QCOMPARE(editor->previewMessage(), QString::fromStdString(message));
    auto* label = editor->findChild<QLabel*>("message");
    QVERIFY(label && label->isVisible());
    QCOMPARE(label->text(), QString::fromStdString(message));
    QVERIFY(!editor->preview()->isVisible());
    SavePicture(editor, "inconsistent_pulse");
    QVERIFY(t::WaitCompiled(w->document()));
    QVERIFY(w->document()->hasErrors());  // the compiler says the same
    bool same = false;
    for (const flexdyn::Diagnostic& d : w->document()->diagnostics().items())
      same = same || d.message == message;
    QVERIFY(same);
    // A typed value the reader rejects by range: not applied.
    TypeInto(editor->parameterBox("width"), "-1 s");
    QVERIFY(!errors.isEmpty());
    QCOMPARE(w->document()->spec().wheels[2].torque.width, 50.0);

    w->document()->undoStack()->undo();
    QVERIFY(editor->previewMessage().isEmpty());
    QVERIFY(!label->isVisible());
    const LoadFunctionSpec& restored = w->document()->spec().wheels[2].torque;
    QCOMPARE(restored.width, 15.0);
    ExpectPreviewIsTheCoreFunction(editor, 120.0, [&](double t) { return LoadFunction(restored).Value(t); });
  }

  void typeSwitchAndListText() {
    auto w = OpenSample("reaction_wheel_bus.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "rw4");  // torque: 0.01 N m, a constant
    TimeFunctionEditor* editor = Editor(w.get(), "torque");
    QVERIFY(editor);
    QCOMPARE(editor->typeBox()->currentText(), QString("constant"));
    QVERIFY(!editor->preview()->isVisible());  // nothing to see in a constant
    ChooseInCombo(editor->typeBox(), "polynomial");
    const LoadFunctionSpec& torque = w->document()->spec().wheels[3].torque;
    QCOMPARE(torque.kind, LoadFunctionSpec::Kind::kTimeFunction);
    QCOMPARE(torque.function.kind, TimeFunctionSpec::Kind::kPolynomial);
    QCOMPARE(torque.function.coefficients, std::vector<double>{0.0});
    QCOMPARE(w->document()->undoStack()->count(), 1);
    QLineEdit* list = editor->listEdit();
    QVERIFY(list);
    QCOMPARE(list->text(), QString("0"));
    // c1 is in N m/s: "1 N m" for it is what the reader rejects.
    QSignalSpy errors(editor, &TimeFunctionEditor::inputError);
    ShowInScrollArea(list);
    list->selectAll();
    QTest::keyClicks(list, "0.01, 1 N m");
    QTest::keyClick(list, Qt::Key_Return);
    QVERIFY(!errors.isEmpty());
    QVERIFY(errors.last().at(0).toString().startsWith("c1: "));
    QCOMPARE(w->document()->spec().wheels[3].torque.function.coefficients, std::vector<double>{0.0});
    list->selectAll();
    QTest::keyClicks(list, "0.01, -0.5 N m/min");
    QTest::keyClick(list, Qt::Key_Return);
    const LoadFunctionSpec& edited = w->document()->spec().wheels[3].torque;
    QCOMPARE(edited.function.coefficients, (std::vector<double>{0.01, -0.5 / 60.0}));
    QCOMPARE(errors.last().at(0).toString(), QString());
    QCOMPARE(w->document()->undoStack()->count(), 2);
    ExpectPreviewIsTheCoreFunction(editor, 120.0, [&](double t) { return LoadFunction(edited).Value(t); });
    SavePicture(editor, "polynomial_torque");
    // Undo the list, then the type: the rows follow.
    w->document()->undoStack()->undo();
    QCOMPARE(list->text(), QString("0"));
    w->document()->undoStack()->undo();
    QCOMPARE(w->document()->spec().wheels[3].torque.kind, LoadFunctionSpec::Kind::kConstant);
    QCOMPARE(editor->typeBox()->currentText(), QString("constant"));
    QVERIFY(editor->listEdit() == nullptr);
    QCOMPARE(editor->parameterBox("value")->value(), 0.01);
  }

  // A press-and-hold on the spin box's up arrow steps the value several times (the press, then
  // the spin box's own auto-repeat timers: after ~500 ms, then every ~150 ms) and is one undo
  // step. The hold lasts until three repeats have arrived, not for a fixed time: on a loaded
  // machine the repeats come late (a 900 ms hold once saw only the first one). The same with the
  // keyboard: a held Up key (its auto-repeat presses sent as such) is one undo step as well.
  void heldArrowIsOneUndoStep() {
    auto w = OpenSample("gimballed_antenna.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "azimuth");
    TimeFunctionEditor* editor = Editor(w.get(), "coordinates.theta3.prescribed");
    QVERIFY(editor);
    QCOMPARE(editor->typeBox()->currentText(), QString("spin_up"));
    QuantitySpinBox* duration = editor->parameterBox("duration");
    QVERIFY(duration);
    QCOMPARE(duration->value(), 20.0);
    ShowInScrollArea(duration);
    QStyleOptionSpinBox option;
    option.initFrom(duration);
    option.subControls = QStyle::SC_SpinBoxUp;
    const QRect up = duration->style()->subControlRect(QStyle::CC_SpinBox, &option, QStyle::SC_SpinBoxUp, duration);
    QSignalSpy steps(duration, qOverload<double>(&QDoubleSpinBox::valueChanged));
    QTest::mousePress(duration, Qt::LeftButton, {}, up.center());
    QCOMPARE(steps.count(), 1);  // the press itself
    QTRY_VERIFY2_WITH_TIMEOUT(steps.count() >= 4,
                              qPrintable(QString("%1 steps while held").arg(steps.count())), 30000);
    QTest::mouseRelease(duration, Qt::LeftButton, {}, up.center());
    const TimeFunctionSpec& spun = w->document()->spec().hinges[1].coordinates[2].prescribed;
    QCOMPARE(spun.duration, duration->value());  // every step reached the document
    QVERIFY2(spun.duration > 20.0 + 2.0, qPrintable(QString("duration %1: too few repeats").arg(spun.duration)));
    QCOMPARE(w->document()->undoStack()->count(), 1);  // the steps merged
    ExpectPreviewIsTheCoreFunction(editor, 60.0, [&](double t) { return TimeFunction(spun).Value(t); });
    w->document()->undoStack()->undo();
    QCOMPARE(w->document()->spec().hinges[1].coordinates[2].prescribed.duration, 20.0);
    QCOMPARE(duration->value(), 20.0);

    // Up held: a press, auto-repeats (each a release and a press marked auto-repeat, as the
    // platform sends them), the release. Sent one after the other, without the event loop: no
    // spin-box timer runs, each press is one step.
    steps.clear();
    QTest::simulateEvent(duration, true, Qt::Key_Up, Qt::NoModifier, QString(), false);
    for (int i = 0; i < 4; ++i) {
      QTest::simulateEvent(duration, false, Qt::Key_Up, Qt::NoModifier, QString(), true);
      QTest::simulateEvent(duration, true, Qt::Key_Up, Qt::NoModifier, QString(), true);
    }
    QTest::simulateEvent(duration, false, Qt::Key_Up, Qt::NoModifier, QString(), false);
    QVERIFY2(steps.count() >= 5, qPrintable(QString("%1 steps").arg(steps.count())));
    const TimeFunctionSpec& keyed = w->document()->spec().hinges[1].coordinates[2].prescribed;
    QCOMPARE(keyed.duration, duration->value());
    QVERIFY2(keyed.duration >= 20.0 + 5.0, qPrintable(QString("duration %1").arg(keyed.duration)));
    QCOMPARE(w->document()->undoStack()->count(), 1);  // the undone hold was replaced: one step
    QCOMPARE(w->document()->undoStack()->index(), 1);
    w->document()->undoStack()->undo();
    QCOMPARE(w->document()->spec().hinges[1].coordinates[2].prescribed.duration, 20.0);
  }

  // A prescribed table's after_end: "not given" shows the default's warning (the compiler's
  // too), hold_rate / error are chosen in the combo box, each one undo step, the preview is the
  // core's function with that choice, and the file saved and read back holds it. Load-function
  // tables have no after_end (the file takes it for prescribed motion only).
  void tableAfterEndChosenUndoneSavedAndReopened() {
    auto w = OpenSample("gimballed_antenna.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "azimuth");
    TimeFunctionEditor* editor = Editor(w.get(), "coordinates.theta3.prescribed");
    QVERIFY(editor);
    QVERIFY(editor->afterEndBox() == nullptr);  // spin_up: no table
    auto prescribed = [&]() -> const TimeFunctionSpec& {
      return w->document()->spec().hinges[1].coordinates[2].prescribed;
    };
    ChooseInCombo(editor->typeBox(), "table");
    QCOMPARE(prescribed().kind, TimeFunctionSpec::Kind::kTable);
    QLineEdit* list = editor->listEdit();
    QVERIFY(list);
    ShowInScrollArea(list);
    list->setFocus();
    list->selectAll();
    QTest::keyClicks(list, "0, 0; 10 s, 20 deg; 20 s, 30 deg");
    QTest::keyClick(list, Qt::Key_Return);
    QCOMPARE(prescribed().table_time, (std::vector<double>{0, 10, 20}));
    QCOMPARE(w->document()->undoStack()->count(), 2);
    QComboBox* after_end = editor->afterEndBox();
    QVERIFY(after_end);
    QCOMPARE(after_end->count(), 4);
    QCOMPARE(after_end->currentIndex(), 0);  // not given
    QCOMPARE(prescribed().after_end, TimeFunctionSpec::AfterEnd::kUnspecified);
    // t_end = 60 s is past the table's 20 s: the editor says what the default does, and the
    // compiler warns.
    QVERIFY2(editor->afterEndNote().startsWith("Not given: after t = 20 s the last value is held"),
             qPrintable(editor->afterEndNote()));
    auto* note = editor->findChild<QLabel*>("afterEndNote");
    QVERIFY(note);
    QTRY_VERIFY(note->isVisible());
    QCOMPARE(note->text(), editor->afterEndNote());
    auto warns = [&] {
      if (!t::WaitCompiled(w->document())) return false;
      for (const flexdyn::Diagnostic& d : w->document()->diagnostics().items())
        if (d.severity == flexdyn::Severity::kWarning && d.message.find("the table ends at t = 20 s") != std::string::npos)
          return true;
      return false;
    };
    QVERIFY(warns());
    SavePicture(editor, "table_after_end_not_given");

    ChooseInCombo(after_end, "hold_rate");
    QCOMPARE(prescribed().after_end, TimeFunctionSpec::AfterEnd::kHoldRate);
    QCOMPARE(w->document()->undoStack()->count(), 3);
    QVERIFY(editor->afterEndNote().isEmpty());
    QVERIFY(!note->isVisible());
    QVERIFY(!warns());
    const TimeFunctionSpec hold_rate = prescribed();
    ExpectPreviewIsTheCoreFunction(editor, 60.0, [&](double t) { return TimeFunction(hold_rate).Value(t); });
    QVERIFY(TimeFunction(hold_rate).Value(60.0) > 30 * kDeg);  // on past the table's end
    ShowInScrollArea(editor->preview());
    SavePicture(editor, "table_after_end_hold_rate");
    SavePicture(w.get(), "table_after_end_window");

    ChooseInCombo(after_end, "error");
    QCOMPARE(prescribed().after_end, TimeFunctionSpec::AfterEnd::kError);
    QVERIFY(editor->afterEndNote().startsWith("A run past t = 20 s is refused"));
    QCOMPARE(note->text(), editor->afterEndNote());
    QVERIFY(note->isVisible());
    QCOMPARE(w->document()->undoStack()->count(), 4);

    // Undo, undo: hold_rate, then not given again; redo.
    w->document()->undoStack()->undo();
    QCOMPARE(prescribed().after_end, TimeFunctionSpec::AfterEnd::kHoldRate);
    QCOMPARE(editor->afterEndBox()->currentText(), QString("hold_rate"));
    w->document()->undoStack()->undo();
    QCOMPARE(prescribed().after_end, TimeFunctionSpec::AfterEnd::kUnspecified);
    QCOMPARE(editor->afterEndBox()->currentIndex(), 0);
    QVERIFY(!editor->afterEndNote().isEmpty());
    w->document()->undoStack()->redo();
    QCOMPARE(prescribed().after_end, TimeFunctionSpec::AfterEnd::kHoldRate);

    // Saved and read back.
    const QString path = t::ScratchDir("time_function_after_end") + "/antenna_table.yaml";
    QVERIFY(w->files()->saveTo(path));
    flexdyn::Diagnostics d;
    const flexdyn::ModelSpec back = flexdyn::io::ReadModelFile(path.toStdString(), &d);
    QVERIFY2(!d.has_errors(), d.FormatAll().c_str());
    // (The spin_up parameters the editor keeps for switching back are not in the file.)
    const TimeFunctionSpec& read = back.hinges[1].coordinates[2].prescribed;
    QCOMPARE(read.kind, TimeFunctionSpec::Kind::kTable);
    QCOMPARE(read.table_time, prescribed().table_time);
    QCOMPARE(read.table_value, prescribed().table_value);
    QCOMPARE(back.hinges[1].coordinates[2].prescribed.after_end, TimeFunctionSpec::AfterEnd::kHoldRate);
    auto reopened = std::make_unique<MainWindow>(QString(), 0);
    QVERIFY(reopened->document()->load(path, &d));
    reopened->select({SpecSection::kHinge, 1});
    auto* shown = qobject_cast<TimeFunctionEditor*>(
        reopened->propertyForm()->editorFor("coordinates.theta3.prescribed"));
    QVERIFY(shown && shown->afterEndBox());
    QCOMPARE(shown->afterEndBox()->currentText(), QString("hold_rate"));

    // A load function's table: no after_end.
    TimeFunctionEditor load(flexdyn::io::FindField(SpecSection::kWheel, "torque"));
    LoadFunctionSpec torque;
    torque.kind = LoadFunctionSpec::Kind::kTimeFunction;
    torque.function.kind = TimeFunctionSpec::Kind::kTable;
    torque.function.table_time = {0, 1};
    torque.function.table_value = {0, 1};
    load.setValue(torque);
    QCOMPARE(load.typeBox()->currentText(), QString("table"));
    QVERIFY(load.listEdit() && !load.afterEndBox());
  }

  void loadComponentsAreEditable() {
    auto w = OpenSample("hub_appendage_loads.yaml");
    QVERIFY(w);
    ClickTreeItem(w.get(), "hub_kick");
    QCOMPARE(w->selectedItem(), (SpecItem{SpecSection::kLoad, 0}));
    auto* frame = qobject_cast<QComboBox*>(w->propertyForm()->editorFor("frame"));
    QVERIFY(frame);
    QCOMPARE(frame->currentText(), QString("inertial"));
    auto* sensor = qobject_cast<QComboBox*>(w->propertyForm()->editorFor("sensor"));
    QVERIFY(sensor);
    QCOMPARE(sensor->currentText(), QString("hub_imu"));
    for (const char* key : {"force[x]", "force[y]", "force[z]", "torque[x]", "torque[y]"}) {
      TimeFunctionEditor* e = Editor(w.get(), key);
      QVERIFY2(e, key);
      QCOMPARE(e->typeBox()->currentText(), QString("constant"));
    }
    TimeFunctionEditor* kick = Editor(w.get(), "torque[z]");
    QVERIFY(kick);
    QCOMPARE(kick->typeBox()->currentText(), QString("pulse_train"));
    QCOMPARE(kick->parameterBox("amplitude")->value(), 2.0);
    TypeInto(kick->parameterBox("amplitude"), "3.5");
    const LoadFunctionSpec& torque = w->document()->spec().loads[0].torque[2];
    QCOMPARE(torque.amplitude, 3.5);
    ExpectPreviewIsTheCoreFunction(kick, w->document()->spec().simulation.t_end,
                                   [&](double t) { return LoadFunction(torque).Value(t); });
    SavePicture(w->propertyForm(), "load_form");
    ChooseInCombo(frame, "body");
    QCOMPARE(w->document()->spec().loads[0].frame, flexdyn::LoadSpec::Frame::kBody);
    QCOMPARE(w->document()->undoStack()->count(), 2);
  }
};

FLEXDYN_WORKBENCH_TEST_MAIN(TimeFunctionEditorTest)
#include "time_function_editor_test.moc"
