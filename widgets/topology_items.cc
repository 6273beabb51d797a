#include "widgets/topology_items.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QStyleOptionGraphicsItem>
#include <QtMath>

namespace flexdyn::widgets {
namespace {

constexpr double kWidth = 150.0;
constexpr double kPortRadius = 6.0;

double NodeHeight(const TopologyNode& n) {
  if (n.kind == TopologyNode::Kind::kGround) return 34.0;
  return 46.0 + 16.0 * ((n.sensors.size() + n.wheels.size() + 1) / 2);
}

QString Describe(const TopologyNode& n) {
  if (n.kind == TopologyNode::Kind::kGround) return "inertial frame";
  QString text = n.mass_kg > 0 ? QString("%1 kg").arg(n.mass_kg, 0, 'g', 4) : QString("FE mass");
  if (n.kind == TopologyNode::Kind::kFlexible) text += QString(", %1 modes").arg(n.num_modes);
  return text;
}

}  // namespace

NodeItem::NodeItem(const TopologyNode& node) : node_(node) {
  setFlags(ItemIsMovable | ItemIsSelectable | ItemSendsGeometryChanges);
  setZValue(1);
  setToolTip(node.name + "\n" + Describe(node) +
             (node.sensors.isEmpty() ? "" : "\nsensors: " + node.sensors.join(", ")) +
             (node.wheels.isEmpty() ? "" : "\nwheels: " + node.wheels.join(", ")));
}

QRectF NodeItem::box() const { return QRectF(0, 0, kWidth, NodeHeight(node_)); }

QRectF NodeItem::boundingRect() const { return box().adjusted(-3, -3, kPortRadius + 3, 3); }

QPointF NodeItem::portCenter() const { return QPointF(kWidth, box().height() / 2); }

bool NodeItem::isOnPort(const QPointF& p) const {
  return QLineF(p, portCenter()).length() <= kPortRadius + 3;
}

QPointF NodeItem::anchorToward(const QPointF& toward) const {
  const QRectF r = box().translated(pos());
  const QPointF c = r.center();
  const QPointF d = toward - c;
  if (qFuzzyIsNull(d.x()) && qFuzzyIsNull(d.y())) return c;
  const double sx = qAbs(d.x()) > 1e-9 ? (r.width() / 2) / qAbs(d.x()) : 1e9;
  const double sy = qAbs(d.y()) > 1e-9 ? (r.height() / 2) / qAbs(d.y()) : 1e9;
  return c + d * std::min(sx, sy);
}

void NodeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  painter->setRenderHint(QPainter::Antialiasing);
  const QRectF r = box();
  const bool selected = isSelected();
  QPen border(selected ? QColor(30, 110, 230) : node_.has_error ? QColor(210, 30, 30) : QColor(70, 70, 70),
              selected || node_.has_error ? 2.5 : 1.2);
  if (node_.kind == TopologyNode::Kind::kGround) {
    painter->setPen(border);
    painter->setBrush(QBrush(QColor(200, 200, 200), Qt::BDiagPattern));
    painter->drawRect(r);
  } else {
    const bool flexible = node_.kind == TopologyNode::Kind::kFlexible;
    painter->setBrush(flexible ? QColor(222, 242, 222) : QColor(225, 232, 245));
    if (flexible) {
      border.setStyle(Qt::DashLine);
      if (!selected && !node_.has_error) border.setColor(QColor(40, 130, 60));
    }
    painter->setPen(border);
    painter->drawRoundedRect(r, 8, 8);
  }
  QFont bold = painter->font();
  bold.setBold(true);
  painter->setFont(bold);
  painter->setPen(Qt::black);
  painter->drawText(QRectF(8, 4, kWidth - 16, 18), Qt::AlignLeft | Qt::AlignVCenter, node_.name);
  QFont small = painter->font();
  small.setBold(false);
  small.setPointSizeF(small.pointSizeF() * 0.85);
  painter->setFont(small);
  if (node_.kind != TopologyNode::Kind::kGround)
    painter->drawText(QRectF(8, 22, kWidth - 16, 16), Qt::AlignLeft | Qt::AlignVCenter, Describe(node_));
  // Badges: sensors (grey) and wheels (orange), two per row.
  QStringList labels;
  QVector<bool> is_wheel;
  for (const QString& s : node_.sensors) labels << s, is_wheel << false;
  for (const QString& w : node_.wheels) labels << w, is_wheel << true;
  for (int k = 0; k < labels.size(); ++k) {
    const QRectF chip(6 + (k % 2) * 70, 42 + (k / 2) * 16, 66, 14);
    painter->setPen(Qt::NoPen);
    painter->setBrush(is_wheel[k] ? QColor(250, 200, 120) : QColor(210, 210, 210));
    painter->drawRoundedRect(chip, 6, 6);
    painter->setPen(Qt::black);
    const QString text = (is_wheel[k] ? "W " : "S ") + labels[k];
    painter->drawText(chip.adjusted(4, 0, -2, 0), Qt::AlignLeft | Qt::AlignVCenter,
                      QFontMetricsF(small).elidedText(text, Qt::ElideRight, chip.width() - 6));
  }
  // Connect port.
  painter->setPen(QPen(QColor(60, 60, 60), 1));
  painter->setBrush(QColor(255, 255, 255));
  painter->drawEllipse(portCenter(), kPortRadius, kPortRadius);
}

QVariant NodeItem::itemChange(GraphicsItemChange change, const QVariant& value) {
  if (change == ItemPositionHasChanged) {
    for (EdgeItem* e : edges_) e->updatePath();
    emit moved(node_.name, pos());
  }
  return QGraphicsObject::itemChange(change, value);
}

EdgeItem::EdgeItem(const TopologyEdge& edge, NodeItem* from, NodeItem* to, int parallel)
    : edge_(edge), from_(from), to_(to), parallel_(parallel) {
  setFlags(ItemIsSelectable);
  setZValue(0);
  setToolTip(QString("hinge %1: %2 -> %3 (%4)%5")
                 .arg(edge.name, edge.from, edge.to, edge.type,
                      edge.loop ? ", closes a loop" : ""));
  from_->addEdge(this);
  to_->addEdge(this);
  updatePath();
}

void EdgeItem::updatePath() {
  prepareGeometryChange();
  const QPointF c1 = from_->sceneBoundingRect().center(), c2 = to_->sceneBoundingRect().center();
  QPointF d = c2 - c1;
  const double len = std::max(1.0, std::hypot(d.x(), d.y()));
  const QPointF normal(-d.y() / len, d.x() / len);
  const double bend = parallel_ == 0 ? 0.0 : 40.0 * ((parallel_ + 1) / 2) * (parallel_ % 2 ? 1 : -1);
  const QPointF control = (c1 + c2) / 2 + normal * bend;
  const QPointF a = from_->anchorToward(control), b = to_->anchorToward(control);
  QPainterPath path(a);
  path.quadTo(control, b);
  setPath(path);
  head_ = b;
  const QPointF dir = b - path.pointAtPercent(0.95);
  const double dl = std::max(1e-9, std::hypot(dir.x(), dir.y()));
  head_dir_ = dir / dl;
  // The label sits beside the middle of the arrow, on the side the curve bends to.
  label_pos_ = path.pointAtPercent(0.5) + normal * (bend >= 0 ? -14.0 : 14.0);
}

QRectF EdgeItem::boundingRect() const {
  return QGraphicsPathItem::boundingRect().united(QRectF(label_pos_ - QPointF(80, 20), QSizeF(160, 40)));
}

QPainterPath EdgeItem::shape() const {
  QPainterPathStroker stroker;
  stroker.setWidth(10);
  QPainterPath s = stroker.createStroke(path());
  s.addRect(QRectF(label_pos_ - QPointF(60, 9), QSizeF(120, 18)));
  return s;
}

void EdgeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  painter->setRenderHint(QPainter::Antialiasing);
  QColor color = !edge_.valid || edge_.has_error ? QColor(200, 30, 30) : edge_.loop ? QColor(220, 120, 0) : QColor(50, 50, 50);
  if (isSelected()) color = QColor(30, 110, 230);
  QPen pen(color, isSelected() ? 2.5 : 1.6);
  if (edge_.loop) pen.setStyle(Qt::DashLine);
  painter->setPen(pen);
  painter->setBrush(Qt::NoBrush);
  painter->drawPath(path());
  const QPointF n(-head_dir_.y(), head_dir_.x());
  QPolygonF arrow({head_, head_ - head_dir_ * 12 + n * 5, head_ - head_dir_ * 12 - n * 5});
  painter->setBrush(color);
  painter->setPen(Qt::NoPen);
  painter->drawPolygon(arrow);
  const QString label = edge_.name + ": " + edge_.type;
  QFont font = painter->font();
  font.setPointSizeF(font.pointSizeF() * 0.85);
  painter->setFont(font);
  const QRectF text_rect = QFontMetricsF(font).boundingRect(label).adjusted(-4, -1, 4, 1);
  const QRectF box(label_pos_ - text_rect.center(), text_rect.size());
  painter->setBrush(QColor(255, 255, 255, 230));
  painter->drawRoundedRect(box, 4, 4);
  painter->setPen(color);
  painter->drawText(box, Qt::AlignCenter, label);
}

}  // namespace flexdyn::widgets
