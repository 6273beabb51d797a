#include "widgets/run_series_set.h"

#include <stdexcept>

namespace flexdyn::widgets {
namespace {

// 20 Hz: smooth enough for a live run, cheap with decimated repaints.
constexpr int kDefaultPollInterval_ms = 50;

const QColor kRunPalette[] = {QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28),
                              QColor(0x2c, 0xa0, 0x2c), QColor(0xff, 0x7f, 0x0e),
                              QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                              QColor(0xe3, 0x77, 0xc2), QColor(0x7f, 0x7f, 0x7f),
                              QColor(0xbc, 0xbd, 0x22), QColor(0x17, 0xbe, 0xcf)};
constexpr int kNumRunColors = sizeof(kRunPalette) / sizeof(kRunPalette[0]);

}  // namespace

QColor RunPaletteColor(int slot) { return kRunPalette[((slot % kNumRunColors) + kNumRunColors) % kNumRunColors]; }

QPen RunComponentPen(const QColor& run_color, int component) {
  static const QVector<qreal> kDashes[] = {{}, {6.0, 3.0}, {1.5, 2.0}, {6.0, 2.5, 1.5, 2.5},
                                           {10.0, 3.0}};
  constexpr int kNumDashes = sizeof(kDashes) / sizeof(kDashes[0]);
  const int k = std::max(component, 0);
  // Every other cycle of dash patterns a darker shade, so ten components stay distinct.
  const QColor color = (k / kNumDashes) % 2 == 0 ? run_color : run_color.darker(160);
  QPen pen(color, 1.4);
  if (!kDashes[k % kNumDashes].isEmpty()) pen.setDashPattern(kDashes[k % kNumDashes]);
  pen.setCosmetic(true);
  return pen;
}

RunSeriesSet::RunSeriesSet(QObject* parent) : QObject(parent) {
  timer_.setInterval(kDefaultPollInterval_ms);
  connect(&timer_, &QTimer::timeout, this, [this] { poll(); });
}

RunSeriesSet::~RunSeriesSet() = default;

RunEntry* RunSeriesSet::find(int run_id) {
  auto it = runs_.find(run_id);
  return it == runs_.end() ? nullptr : &it->second;
}

const RunEntry* RunSeriesSet::run(int run_id) const {
  auto it = runs_.find(run_id);
  return it == runs_.end() ? nullptr : &it->second;
}

bool RunSeriesSet::isAnyRunLive() const {
  for (const auto& [id, entry] : runs_)
    if (entry.live) return true;
  return false;
}

int RunSeriesSet::freePaletteSlot() const {
  for (int slot = 0;; ++slot) {
    bool used = false;
    for (const auto& [id, entry] : runs_) used = used || entry.color == RunPaletteColor(slot);
    if (!used || slot >= kNumRunColors) return slot;
  }
}

void RunSeriesSet::addRun(int run_id, const QString& name,
                          std::shared_ptr<const integration::TimeHistory> history) {
  if (!history) throw std::invalid_argument("RunSeriesSet::addRun: run " + std::to_string(run_id) +
                                            " has no history");
  if (find(run_id) != nullptr) removeRun(run_id);
  RunEntry entry;
  entry.id = run_id;
  entry.name = name;
  entry.color = RunPaletteColor(freePaletteSlot());
  entry.series = std::make_shared<RunSeries>(std::move(history));
  runs_.emplace(run_id, std::move(entry));
  order_.append(run_id);
  emit runAdded(run_id);
}

void RunSeriesSet::setRunLive(int run_id, bool live) {
  RunEntry* entry = find(run_id);
  if (entry == nullptr || entry->live == live) {
    if (entry != nullptr && !live && entry->series->update() > 0) emit rowsAppended({run_id});
    return;
  }
  entry->live = live;
  if (live) {
    if (!timer_.isActive()) timer_.start();
  } else if (!isAnyRunLive()) {
    timer_.stop();
  }
  emit runLiveChanged(run_id, live);
  // Both ways: rows written before going live, or the last rows of a finished run.
  if (entry->series->update() > 0) emit rowsAppended({run_id});
}

void RunSeriesSet::removeRun(int run_id) {
  if (find(run_id) == nullptr) return;
  emit runAboutToBeRemoved(run_id);
  runs_.erase(run_id);
  order_.removeAll(run_id);
  if (!isAnyRunLive()) timer_.stop();
}

void RunSeriesSet::setRunVisible(int run_id, bool visible) {
  RunEntry* entry = find(run_id);
  if (entry == nullptr || entry->visible == visible) return;
  entry->visible = visible;
  emit runVisibilityChanged(run_id, visible);
}

int RunSeriesSet::poll() {
  QList<int> grown;
  int rows = 0;
  for (int id : order_) {
    RunEntry& entry = runs_.at(id);
    if (!entry.live) continue;
    const int n = entry.series->update();
    if (n > 0) grown.append(id);
    rows += n;
  }
  if (!grown.isEmpty()) emit rowsAppended(grown);
  return rows;
}

}  // namespace flexdyn::widgets
