// SPDX-License-Identifier: BSD-3-Clause
#include "pqLabelPickerWidget.h"

#include "pqApplicationCore.h"
#include "pqCoreUtilities.h"
#include "pqLabelInventory.h"
#include "pqSettings.h"

#include <vtkCommand.h>
#include <vtkSMProperty.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>

#include <QColor>
#include <QEvent>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QIcon>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSet>
#include <QShowEvent>
#include <QStyle>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace
{
enum Column
{
  ValueColumn = 0,
  NameColumn = 1,
  VoxelsColumn = 2,
  VolumeColumn = 3
};

const char* const HeaderKey = "MultiMaterialMeshing/LabelPickerColumns";

QIcon Swatch(double r, double g, double b)
{
  QPixmap pm(14, 14);
  pm.fill(QColor::fromRgbF(qBound(0.0, r, 1.0), qBound(0.0, g, 1.0), qBound(0.0, b, 1.0)));
  return QIcon(pm);
}

// Sorts the value and voxel columns numerically.
class Item : public QTreeWidgetItem
{
public:
  using QTreeWidgetItem::QTreeWidgetItem;
  bool operator<(const QTreeWidgetItem& other) const override
  {
    const int c = this->treeWidget() ? this->treeWidget()->sortColumn() : 0;
    if (c == NameColumn)
    {
      return this->text(c) < other.text(c);
    }
    return this->data(c, Qt::UserRole).toDouble() < other.data(c, Qt::UserRole).toDouble();
  }
};
}

pqLabelPickerWidget::pqLabelPickerWidget(
  vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent)
  : Superclass(proxy, parent)
{
  this->setProperty(property);
  // No label column beside it: the picker takes the panel's whole width (the property's group,
  // or the search box, names it).
  this->setShowLabel(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  this->Search = new QLineEdit(this);
  this->Search->setObjectName("Search");
  this->Search->setPlaceholderText("Search name or value");
  this->Search->setClearButtonEnabled(true);
  layout->addWidget(this->Search);
  layout->addLayout(this->createButtons());
  this->createTree();
  layout->addWidget(this->Tree);
  this->Summary = new QLabel(this);
  this->Summary->setObjectName("Summary");
  this->Summary->setWordWrap(true);
  layout->addWidget(this->Summary);

  QObject::connect(this->Search, &QLineEdit::textChanged, this, &pqLabelPickerWidget::filter);
  QObject::connect(this->Tree, &QTreeWidget::itemChanged, this, &pqLabelPickerWidget::itemChanged);
  this->refresh();
  this->addPropertyLink(this, "labels", SIGNAL(labelsChanged()), property);
  // After every update of the filter (its input, or the label names file, may have changed).
  if (proxy)
  {
    pqCoreUtilities::connect(proxy, vtkCommand::UpdateDataEvent, this, SLOT(refresh()));
  }
}

QHBoxLayout* pqLabelPickerWidget::createButtons()
{
  auto* all = new QPushButton("All", this);
  all->setObjectName("SelectAll");
  all->setToolTip("Check every listed label (those the search shows)");
  auto* none = new QPushButton("None", this);
  none->setObjectName("SelectNone");
  none->setToolTip("Uncheck every label (an empty list extracts every label)");
  auto* refresh = new QPushButton("Refresh", this);
  refresh->setObjectName("Refresh");
  refresh->setToolTip("List the labels of the input again (after the input changed)");
  auto* row = new QHBoxLayout();
  for (QPushButton* b : { all, none, refresh })
  {
    // Share the row, down to the text's width: the three fit a narrow panel.
    b->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    b->setMinimumWidth(b->fontMetrics().horizontalAdvance(b->text()) + 12);
    row->addWidget(b, 1);
  }
  QObject::connect(all, &QPushButton::clicked, this, &pqLabelPickerWidget::selectAll);
  QObject::connect(none, &QPushButton::clicked, this, &pqLabelPickerWidget::selectNone);
  QObject::connect(refresh, &QPushButton::clicked, this, &pqLabelPickerWidget::refresh);
  return row;
}

void pqLabelPickerWidget::createTree()
{
  this->Tree = new QTreeWidget(this);
  this->Tree->setObjectName("LabelTree");
  this->Tree->setRootIsDecorated(false);
  this->Tree->setUniformRowHeights(true);
  // Fits the default panel: the name column takes what the value, count and volume columns
  // leave (long names are elided, the full name is the tooltip); those three start compact and
  // keep the widths the user gives them, across sessions.
  this->Tree->setHeaderLabels({ "Value", "Name", "Voxels", "mm\u00b3" });
  this->Tree->setTextElideMode(Qt::ElideRight);
  this->sizeColumns(this->Tree->header());
  this->Tree->setSortingEnabled(true);
  this->Tree->sortByColumn(ValueColumn, Qt::AscendingOrder);
  this->Tree->setMinimumHeight(160);
  // Never a horizontal scroll bar: the name column gives way (elided), and below the width
  // where it would drop under ten characters the mm³ column hides (the voxels stay).
  this->Tree->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  this->Tree->viewport()->installEventFilter(this);
}

void pqLabelPickerWidget::sizeColumns(QHeaderView* header)
{
  header->setMinimumSectionSize(24);
  header->setStretchLastSection(false);
  header->setSectionResizeMode(QHeaderView::Interactive);
  header->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
  // Widths from the font, so that they hold at any scaling: the header's text (and the sort
  // arrow), the value column also its check box.
  const QFontMetrics fm = header->fontMetrics();
  const int arrow = this->style()->pixelMetric(QStyle::PM_HeaderMarkSize) + 4;
  const int box = this->style()->pixelMetric(QStyle::PM_IndicatorWidth) + 6;
  header->resizeSection(ValueColumn,
    std::max(fm.horizontalAdvance("Value") + arrow, fm.horizontalAdvance("0000") + box));
  header->resizeSection(VoxelsColumn, fm.horizontalAdvance("Voxels") + 10);
  this->VolumeWidth = fm.horizontalAdvance("00000") + 10;
  header->resizeSection(VolumeColumn, this->VolumeWidth);
  // The widths the user gave last (the modes stay ours), saved whenever they change.
  if (pqApplicationCore* core = pqApplicationCore::instance())
  {
    const QByteArray saved = core->settings()->value(HeaderKey).toByteArray();
    if (!saved.isEmpty())
    {
      header->restoreState(saved);
      header->setStretchLastSection(false);
      header->setSectionResizeMode(QHeaderView::Interactive);
      header->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
    }
  }
  QObject::connect(header, &QHeaderView::sectionResized, this,
    [header](int, int, int)
    {
      if (pqApplicationCore* core = pqApplicationCore::instance())
      {
        core->settings()->setValue(HeaderKey, header->saveState());
      }
    });
}

pqLabelPickerWidget::~pqLabelPickerWidget() = default;

QList<QVariant> pqLabelPickerWidget::labels() const
{
  QList<QVariant> out;
  for (int i = 0; i < this->Tree->topLevelItemCount(); ++i)
  {
    const QTreeWidgetItem* it = this->Tree->topLevelItem(i);
    if (it->checkState(ValueColumn) == Qt::Checked)
    {
      out.push_back(it->data(ValueColumn, Qt::UserRole).toDouble());
    }
  }
  return out;
}

void pqLabelPickerWidget::setLabels(const QList<QVariant>& values)
{
  QSet<double> wanted;
  for (const QVariant& v : values)
  {
    wanted.insert(v.toDouble());
  }
  this->Updating = true;
  this->Tree->setSortingEnabled(false);
  QSet<double> listed;
  for (int i = 0; i < this->Tree->topLevelItemCount(); ++i)
  {
    QTreeWidgetItem* it = this->Tree->topLevelItem(i);
    const double v = it->data(ValueColumn, Qt::UserRole).toDouble();
    listed.insert(v);
    it->setCheckState(ValueColumn, wanted.contains(v) ? Qt::Checked : Qt::Unchecked);
  }
  // Values the input does not have (yet): keep them, visibly.
  for (double v : wanted)
  {
    if (!listed.contains(v))
    {
      auto* it = new Item(this->Tree);
      it->setText(ValueColumn, QString::number(v));
      it->setData(ValueColumn, Qt::UserRole, v);
      it->setText(NameColumn, "(not in the input)");
      it->setText(VoxelsColumn, "0");
      it->setData(VoxelsColumn, Qt::UserRole, 0.0);
      it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
      it->setCheckState(ValueColumn, Qt::Checked);
    }
  }
  this->Tree->setSortingEnabled(true);
  this->Updating = false;
  this->updateSummary();
}

QString pqLabelPickerWidget::listing() const
{
  QStringList lines;
  for (int i = 0; i < this->Tree->topLevelItemCount(); ++i)
  {
    const QTreeWidgetItem* it = this->Tree->topLevelItem(i);
    lines << QString("%1|%2|%3|%4")
               .arg(it->text(ValueColumn), it->text(NameColumn), it->text(VoxelsColumn))
               .arg(it->checkState(ValueColumn) == Qt::Checked ? 1 : 0);
  }
  return lines.join("\n");
}

void pqLabelPickerWidget::refresh()
{
  const QList<QVariant> checked = this->labels();
  this->Updating = true;
  this->Tree->setSortingEnabled(false);
  this->Tree->clear();
  pqLabelInventory inventory;
  ReadLabelInventory(this->proxy(), inventory);
  this->Tree->headerItem()->setText(VoxelsColumn, inventory.Counted);
  const double unit = inventory.Unit; // the volume of one counted item, 0: no volume column
  for (const pqLabelInventoryEntry& e : inventory.Entries)
  {
    auto* it = new Item(this->Tree);
    it->setText(ValueColumn, e.Value);
    it->setData(ValueColumn, Qt::UserRole, e.Value.toDouble());
    it->setText(NameColumn, e.Name);
    it->setToolTip(NameColumn, e.Name);
    it->setText(VoxelsColumn, e.Count);
    it->setData(VoxelsColumn, Qt::UserRole, e.Count.toDouble());
    it->setTextAlignment(VoxelsColumn, Qt::AlignRight | Qt::AlignVCenter);
    const double volume = unit * e.Count.toDouble();
    // One decimal below 100 mm³, whole mm³ above (five digits fit the column).
    it->setText(
      VolumeColumn, unit > 0 ? QString::number(volume, 'f', volume < 100 ? 1 : 0) : QString());
    it->setData(VolumeColumn, Qt::UserRole, volume);
    if (unit > 0) // the volume also where its column is hidden (a narrow panel)
    {
      it->setToolTip(
        VoxelsColumn, QString("%1 voxels, %2 mm\u00b3").arg(e.Count).arg(volume, 0, 'f', 1));
    }
    it->setTextAlignment(VolumeColumn, Qt::AlignRight | Qt::AlignVCenter);
    if (e.HasColor)
    {
      it->setIcon(NameColumn, Swatch(e.Color[0], e.Color[1], e.Color[2]));
    }
    it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
    it->setCheckState(ValueColumn, Qt::Unchecked);
  }
  this->Tree->setSortingEnabled(true);
  this->Updating = false;
  this->setLabels(checked);
  bool volumes = false;
  for (int i = 0; i < this->Tree->topLevelItemCount() && !volumes; ++i)
  {
    volumes = !this->Tree->topLevelItem(i)->text(VolumeColumn).isEmpty();
  }
  this->HasVolumes = volumes;
  this->fitColumns();
  this->filter(this->Search->text());
}

void pqLabelPickerWidget::selectAll()
{
  this->Updating = true;
  for (int i = 0; i < this->Tree->topLevelItemCount(); ++i)
  {
    QTreeWidgetItem* it = this->Tree->topLevelItem(i);
    if (!it->isHidden())
    {
      it->setCheckState(ValueColumn, Qt::Checked);
    }
  }
  this->Updating = false;
  this->updateSummary();
  Q_EMIT this->labelsChanged();
}

void pqLabelPickerWidget::selectNone()
{
  this->Updating = true;
  for (int i = 0; i < this->Tree->topLevelItemCount(); ++i)
  {
    this->Tree->topLevelItem(i)->setCheckState(ValueColumn, Qt::Unchecked);
  }
  this->Updating = false;
  this->updateSummary();
  Q_EMIT this->labelsChanged();
}

bool pqLabelPickerWidget::eventFilter(QObject* watched, QEvent* event)
{
  if (event->type() == QEvent::Resize && watched == this->Tree->viewport())
  {
    this->fitColumns();
  }
  else if (event->type() == QEvent::Resize && this->Panel && watched == this->Panel->viewport())
  {
    this->fitPanel();
  }
  return this->Superclass::eventFilter(watched, event);
}

void pqLabelPickerWidget::fitPanel()
{
  // ParaView's Properties panel can be wider than its dock (its Display section's rows need
  // more than the default width): keep the picker inside the part that is in view.
  if (!this->Panel)
  {
    return;
  }
  QWidget* viewport = this->Panel->viewport();
  const int left =
    this->mapTo(viewport, QPoint(0, 0)).x() + this->Panel->horizontalScrollBar()->value();
  const int inView = viewport->width() - left - 2;
  this->setMaximumWidth(inView > 120 ? inView : QWIDGETSIZE_MAX);
}

void pqLabelPickerWidget::fitColumns()
{
  const QHeaderView* header = this->Tree->header();
  const int others = header->sectionSize(ValueColumn) + header->sectionSize(VoxelsColumn);
  const int minimumName = header->fontMetrics().horizontalAdvance("L Subthala");
  const int volume = this->Tree->isColumnHidden(VolumeColumn) ? this->VolumeWidth
                                                              : header->sectionSize(VolumeColumn);
  const bool room = this->Tree->viewport()->width() - others - volume >= minimumName;
  const bool hide = !this->HasVolumes || !room;
  if (this->Tree->isColumnHidden(VolumeColumn) != hide)
  {
    this->Tree->setColumnHidden(VolumeColumn, hide);
  }
}

void pqLabelPickerWidget::showEvent(QShowEvent* event)
{
  if (!this->Panel)
  {
    for (QWidget* w = this->parentWidget(); w && !this->Panel; w = w->parentWidget())
    {
      this->Panel = qobject_cast<QScrollArea*>(w);
    }
    if (this->Panel)
    {
      this->Panel->viewport()->installEventFilter(this);
      QTimer::singleShot(0, this, &pqLabelPickerWidget::fitPanel); // once laid out
    }
  }
  // The input may have been computed since the widget was built.
  if (this->Tree->topLevelItemCount() == 0)
  {
    this->refresh();
  }
  this->Superclass::showEvent(event);
}

void pqLabelPickerWidget::filter(const QString& text)
{
  const QString t = text.trimmed();
  for (int i = 0; i < this->Tree->topLevelItemCount(); ++i)
  {
    QTreeWidgetItem* it = this->Tree->topLevelItem(i);
    const bool match = t.isEmpty() || it->text(NameColumn).contains(t, Qt::CaseInsensitive) ||
      it->text(ValueColumn) == t;
    it->setHidden(!match);
  }
}

void pqLabelPickerWidget::itemChanged(QTreeWidgetItem*, int column)
{
  if (this->Updating || column != ValueColumn)
  {
    return;
  }
  this->updateSummary();
  Q_EMIT this->labelsChanged();
}

void pqLabelPickerWidget::updateSummary()
{
  const int n = this->Tree->topLevelItemCount();
  const int k = this->labels().size();
  if (n == 0)
  {
    this->Summary->setText("No labels listed: apply the input first, then press Refresh.");
  }
  else if (k == 0)
  {
    this->Summary->setText(QString("%1 labels in the input; none checked: every label is "
                                   "extracted.")
                             .arg(n));
  }
  else
  {
    this->Summary->setText(QString("%1 of %2 labels checked.").arg(k).arg(n));
  }
}
