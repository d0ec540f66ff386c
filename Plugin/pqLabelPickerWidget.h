// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class pqLabelPickerWidget
 * @brief property widget for a "Labels" list: the labels of the input with name, colour swatch,
 * voxel count and volume in mm^3, check boxes, select all / none and a search box.
 *
 * Used through `panel_widget="mm_label_picker"` on a repeatable double property. The list of
 * labels comes from the proxy's information property `LabelInventory` (one line per label:
 * "value<TAB>count<TAB>name<TAB>r g b", after an optional "#<what is counted>[<TAB>volume of
 * one]" line; voxels by default), pulled when the widget is built, shown, or its
 * Refresh button is pressed. Checked values become the property's elements; none checked is an
 * empty list, which the filters read as "every label". Values in the property that the input
 * does not have stay listed (count 0) so that nothing is lost silently.
 *
 * The Qt property `listing` ("value|name|voxels|checked" per line, in display order) lets GUI
 * tests check what is shown.
 */
#ifndef pqLabelPickerWidget_h
#define pqLabelPickerWidget_h

#include "pqPropertyWidget.h"

#include <QList>
#include <QString>
#include <QVariant>

class QHBoxLayout;
class QHeaderView;
class QLabel;
class QScrollArea;
class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;

class pqLabelPickerWidget : public pqPropertyWidget
{
  Q_OBJECT
  Q_PROPERTY(QList<QVariant> labels READ labels WRITE setLabels NOTIFY labelsChanged)
  Q_PROPERTY(QString listing READ listing)
  typedef pqPropertyWidget Superclass;

public:
  pqLabelPickerWidget(vtkSMProxy* proxy, vtkSMProperty* property, QWidget* parent = nullptr);
  ~pqLabelPickerWidget() override;

  /// The checked label values.
  QList<QVariant> labels() const;
  void setLabels(const QList<QVariant>& values);
  /// What is listed: "value|name|voxels|checked" lines.
  QString listing() const;

Q_SIGNALS:
  void labelsChanged();

public Q_SLOTS:
  /// Pull the input's labels again.
  void refresh();
  void selectAll();
  void selectNone();

protected:
  void showEvent(QShowEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

private Q_SLOTS:
  void filter(const QString& text);
  void itemChanged(QTreeWidgetItem* item, int column);

private:
  // The constructor's parts: the All / None / Refresh row (connected), the label tree, and its
  // column widths (from the font, or as the user last left them).
  QHBoxLayout* createButtons();
  void createTree();
  void sizeColumns(QHeaderView* header);
  void updateSummary();
  void fitColumns(); // hides the mm³ column when the name would get too narrow
  void fitPanel();   // keeps the picker within the part of the Properties panel in view

  QTreeWidget* Tree;
  QLineEdit* Search;
  QLabel* Summary;
  bool Updating = false;
  bool HasVolumes = false;      // the input is an image: the mm³ column has values
  int VolumeWidth = 0;          // the mm³ column's width when shown
  QScrollArea* Panel = nullptr; // the Properties panel's scroll area, if in one
};

#endif
