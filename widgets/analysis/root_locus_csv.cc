#include "widgets/analysis/root_locus_csv.h"

#include <QFile>
#include <cstdio>

namespace flexdyn::widgets {
namespace {

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

}  // namespace

std::string FormatRootLocusCsv(const linear::RootLocus& locus) {
  std::string text = "k,branch,re,im\n";
  for (Eigen::Index i = 0; i < locus.roots.rows(); ++i) {
    for (Eigen::Index b = 0; b < locus.roots.cols(); ++b) {
      text += Num(locus.gains[static_cast<size_t>(i)]) + "," + std::to_string(b + 1) + "," +
              Num(locus.roots(i, b).real()) + "," + Num(locus.roots(i, b).imag()) + "\n";
    }
  }
  return text;
}

bool WriteRootLocusCsv(const linear::RootLocus& locus, const QString& path, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
    if (error != nullptr) *error = QStringLiteral("cannot write '%1': %2").arg(path, file.errorString());
    return false;
  }
  const std::string text = FormatRootLocusCsv(locus);
  if (file.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size())) {
    if (error != nullptr) *error = QStringLiteral("error writing '%1': %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

}  // namespace flexdyn::widgets
