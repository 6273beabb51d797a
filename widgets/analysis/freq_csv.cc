#include "widgets/analysis/freq_csv.h"

#include <QFile>
#include <QStringList>
#include <QTextStream>
#include <cstdio>
#include <string>

namespace flexdyn::widgets {
namespace {

bool Fail(QString* error, const QString& message) {
  if (error != nullptr) *error = message;
  return false;
}

// %.17g as the CLI prints it, so a written table equals the CLI's digit for digit.
std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

}  // namespace

bool WriteFreqResponseCsv(const linear::FrequencyResponse& response, const QString& path,
                          QString* error) {
  const size_t n = response.w_rad_s.size();
  if (response.response.size() != n || response.mag_dB.size() != n || response.phase_deg.size() != n) {
    return Fail(error, path + QStringLiteral(": the response's vectors differ in length"));
  }
  std::string text = std::string(kFreqCsvHeader) + "\n";
  for (size_t i = 0; i < n; ++i) {
    text += Num(response.w_rad_s[i]) + "," + Num(response.response[i].real()) + "," +
            Num(response.response[i].imag()) + "," + Num(response.mag_dB[i]) + "," +
            Num(response.phase_deg[i]) + "\n";
  }
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
    return Fail(error, path + QStringLiteral(": cannot write: ") + file.errorString());
  }
  const QByteArray bytes = QByteArray::fromStdString(text);
  if (file.write(bytes) != bytes.size()) return Fail(error, path + QStringLiteral(": write error"));
  return true;
}

bool ReadFreqResponseCsv(const QString& path, linear::FrequencyResponse* response, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
    return Fail(error, path + QStringLiteral(": cannot open: ") + file.errorString());
  }
  linear::FrequencyResponse r;
  QTextStream in(&file);
  const QString header = in.readLine().trimmed();
  if (header != QLatin1String(kFreqCsvHeader)) {
    return Fail(error, path + QStringLiteral(":1: expected the header '%1', found '%2'")
                              .arg(QLatin1String(kFreqCsvHeader), header));
  }
  int line_number = 1;
  while (!in.atEnd()) {
    const QString line = in.readLine().trimmed();
    ++line_number;
    if (line.isEmpty()) continue;
    const QStringList cells = line.split(QLatin1Char(','));
    double v[5];
    bool ok = cells.size() == 5;
    for (int j = 0; ok && j < 5; ++j) v[j] = cells[j].trimmed().toDouble(&ok);
    if (!ok) {
      return Fail(error, path + QStringLiteral(":%1: expected 5 numbers, found '%2'").arg(line_number).arg(line));
    }
    r.w_rad_s.push_back(v[0]);
    r.response.emplace_back(v[1], v[2]);
    r.mag_dB.push_back(v[3]);
    r.phase_deg.push_back(v[4]);
  }
  *response = std::move(r);
  return true;
}

}  // namespace flexdyn::widgets
