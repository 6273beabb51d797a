#include "widgets/channel_grouping.h"

namespace flexdyn::widgets {

QStringList ChannelGroupPath(const QString& column, QString* leaf) {
  const QStringList parts = column.split(QLatin1Char('.'));
  if (parts.size() == 1) {
    *leaf = column;
    return {QStringLiteral("monitors")};
  }
  *leaf = parts.mid(parts.size() >= 3 ? 2 : 1).join(QLatin1Char('.'));
  return parts.size() >= 3 ? QStringList{parts[0], parts[1]} : QStringList{parts[0]};
}

}  // namespace flexdyn::widgets
