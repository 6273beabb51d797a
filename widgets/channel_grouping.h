#pragma once
// Where an output column goes in the channel tree (widgets/channel_browser.h), by its name.

#include <QString>
#include <QStringList>

namespace flexdyn::widgets {

/// Group path of a column and, in *leaf, its item text: "hinge.h1.theta1" -> {"hinge", "h1"},
/// leaf "theta1"; "wheel.rw1.momentum" -> {"wheel", "rw1"}; "lambda.h2.x" -> {"lambda", "h2"};
/// an undotted name (t, H_x, energy, closure_error, the |H| drifts) -> {"monitors"}.
QStringList ChannelGroupPath(const QString& column, QString* leaf);

}  // namespace flexdyn::widgets
