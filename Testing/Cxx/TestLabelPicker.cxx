// SPDX-License-Identifier: BSD-3-Clause
// The Qt label picker on a real ParaView session (builtin server, the plugin loaded): it lists
// the 32 CIT168 labels of the bundled crop with the names and colours of the label names file
// and the voxel counts of the atlas description (cit168_labels.tsv), the search box filters,
// All / None check what is shown, Apply writes the checked values into the Labels property and
// the contouring then extracts exactly those labels; values the input lacks stay listed.
// Arguments: <plugin .so> <Testing/Data>.
#include "pqLabelPickerWidget.h"

#include "mmLabelTable.h"
#include "mmTestMacros.h"

#include <pqObjectBuilder.h>
#include <pqPVApplicationCore.h>
#include <pqPipelineSource.h>
#include <pqPropertiesPanel.h>
#include <pqServer.h>
#include <pqServerResource.h>
#include <pqSettings.h>
#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkPVArrayInformation.h>
#include <vtkPVDataInformation.h>
#include <vtkPVDataSetAttributesInformation.h>
#include <vtkSMPluginManager.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxyManager.h>
#include <vtkSMSourceProxy.h>
#include <vtkTable.h>

#include <QApplication>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStringList>
#include <QThread>
#include <QTreeWidget>

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

/// ParaView's own Properties panel at its default width (measured in ParaView 5.11's window on
/// first start: the dock is DefaultPanelWidth pixels wide at 100 %; at another QT_SCALE_FACTOR
/// the same in logical pixels), showing the contouring's properties: the picker must fit. No
/// horizontal scroll bar in the panel or in the list, the picker and its three buttons inside
/// the panel, every shown column inside the list, and the name column wide enough for
/// "L Subthala" (ten characters of a name, not "L…").
constexpr int DefaultPanelWidth = 285;

void PanelFits(QApplication& app, pqPipelineSource* dc)
{
  pqPropertiesPanel panel;
  panel.resize(DefaultPanelWidth, 900);
  panel.show();
  panel.setPipelineProxy(dc);  // what selecting it in the Pipeline Browser does
  for (int i = 0; i < 50; ++i) // the panel updates on a timer
  {
    app.processEvents();
    QThread::msleep(10);
  }
  // The panel's picker comes from the plugin (its own copy of the class): found by class name.
  QWidget* picker = nullptr;
  for (QWidget* w : panel.findChildren<QWidget*>())
    if (std::strcmp(w->metaObject()->className(), "pqLabelPickerWidget") == 0)
      picker = w;
  auto* area = panel.findChild<QScrollArea*>();
  if (!picker)
    for (QWidget* w : panel.findChildren<QWidget*>())
      if (QString(w->metaObject()->className()).startsWith("pq"))
        std::printf(
          "  panel child %s %s\n", w->metaObject()->className(), qPrintable(w->objectName()));
  EXPECT(picker && area, "no label picker in the Properties panel");
  if (!picker || !area)
    return;
  auto* tree = picker->findChild<QTreeWidget*>("LabelTree");
  const int inside = area->viewport()->width();
  const int pickerRight = picker->mapTo(area->viewport(), QPoint(picker->width(), 0)).x();
  int buttonsRight = 0;
  for (QPushButton* b : picker->findChildren<QPushButton*>())
    buttonsRight = std::max(buttonsRight, b->mapTo(picker, QPoint(b->width(), 0)).x());
  int columnsRight = 0;
  for (int c = 0; c < 4; ++c)
    if (!tree->isColumnHidden(c))
      columnsRight = std::max(
        columnsRight, tree->header()->sectionViewportPosition(c) + tree->header()->sectionSize(c));
  const int nameWidth = tree->header()->sectionSize(1);
  const int nameNeeded = tree->header()->fontMetrics().horizontalAdvance("L Subthala");
  std::printf("Properties panel %d px (scale %s): picker ends at %d of %d px, buttons at %d of %d, "
              "columns at %d of %d (mm3 %s), name column %d px (needs %d), scroll bars: panel %d, "
              "list %d\n",
    DefaultPanelWidth,
    qgetenv("QT_SCALE_FACTOR").isEmpty() ? "1" : qgetenv("QT_SCALE_FACTOR").data(), pickerRight,
    inside, buttonsRight, picker->width(), columnsRight, tree->viewport()->width(),
    tree->isColumnHidden(3) ? "hidden" : "shown", nameWidth, nameNeeded,
    int(area->horizontalScrollBar()->isVisible()), int(tree->horizontalScrollBar()->isVisible()));
  EXPECT(!area->horizontalScrollBar()->isVisible() && !tree->horizontalScrollBar()->isVisible(),
    "a horizontal scroll bar at the default panel width");
  EXPECT(pickerRight <= inside && buttonsRight <= picker->width(),
    "the picker (%d) or its buttons (%d) pass the panel's edge (%d)", pickerRight, buttonsRight,
    inside);
  EXPECT(columnsRight <= tree->viewport()->width() + 1, "columns end at %d beyond the list's %d px",
    columnsRight, tree->viewport()->width());
  EXPECT(nameWidth >= nameNeeded, "the name column is %d px, names need %d", nameWidth, nameNeeded);
  panel.setPipelineProxy(nullptr);
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::printf("usage: TestLabelPicker <plugin> <Testing/Data>\n");
    return 2;
  }
  const std::string plugin = argv[1], data = argv[2];
  QApplication app(argc, argv);
  int coreArgc = 1;
  char* coreArgv[] = { argv[0], nullptr }; // ParaView's own options: none
  pqPVApplicationCore core(coreArgc, coreArgv);
  pqObjectBuilder* builder = core.getObjectBuilder();
  pqServer* server = builder->createServer(pqServerResource("builtin:"));
  EXPECT(server, "no builtin server");
  if (!vtkSMProxyManager::GetProxyManager()->GetPluginManager()->LoadLocalPlugin(plugin.c_str()))
  {
    std::printf("cannot load %s\n", plugin.c_str());
    return 1;
  }
  pqPipelineSource* reader = builder->createReader("sources", "XMLImageDataReader",
    QStringList(QString::fromStdString(data + "/cit168_labels.vti")), server);
  vtkSMSourceProxy::SafeDownCast(reader->getProxy())->UpdatePipeline();
  pqPipelineSource* dc = builder->createFilter("filters", "MultiMaterialDualContouring", reader);
  vtkSMProxy* proxy = dc->getProxy();
  vtkSMPropertyHelper(proxy, "LabelNamesFile").Set((data + "/cit168_labels_colors.tsv").c_str());
  proxy->UpdateVTKObjects();

  // The picker remembers its column widths in the user's settings: start from none.
  const char* const widthsKey = "MultiMaterialMeshing/LabelPickerColumns";
  core.settings()->remove(widthsKey);
  pqLabelPickerWidget widget(proxy, proxy->GetProperty("Labels"));
  auto* tree = widget.findChild<QTreeWidget*>("LabelTree");
  auto* search = widget.findChild<QLineEdit*>("Search");
  EXPECT(tree && search, "widget parts");
  if (!tree || !search)
    return 1;

  // Expected: names from the colour TSV, voxel counts from the atlas description (the crop
  // holds every labelled voxel).
  std::map<int, std::pair<std::string, long long>> expected;
  {
    std::vector<mm::LabelEntry> names;
    mm::ReadLabelTable(data + "/cit168_labels_colors.tsv", names);
    std::ifstream in(data + "/cit168_labels.tsv");
    std::string line;
    std::getline(in, line); // header
    while (std::getline(in, line))
    {
      std::istringstream f(line);
      std::string value, name, count;
      std::getline(f, value, '\t');
      std::getline(f, name, '\t');
      std::getline(f, count, '\t');
      expected[std::stoi(value)] = { name, std::stoll(count) };
    }
    for (const auto& e : names)
      EXPECT(expected.count(static_cast<int>(e.Value)) && expected[e.Value].first == e.Name,
        "names of the two files differ at %lld", (long long)e.Value);
  }
  const QStringList lines = widget.listing().split('\n', Qt::SkipEmptyParts);
  EXPECT(lines.size() == 32, "%d labels listed", int(lines.size()));
  int right = 0;
  for (const QString& l : lines)
  {
    const QStringList f = l.split('|');
    const int v = f[0].toInt();
    if (f.size() == 4 && expected.count(v) && f[1].toStdString() == expected[v].first &&
      f[2].toLongLong() == expected[v].second && f[3] == "0")
      ++right;
    else
      std::printf("wrong row: %s\n", l.toStdString().c_str());
  }
  EXPECT(right == 32, "%d rows right", right);
  EXPECT(!tree->topLevelItem(0)->icon(1).isNull(), "colour swatch");
  // Volumes in mm^3 beside the voxels (the crop's voxel volume), names in full as tooltips,
  // and every column within the widget at a narrow panel width (names elided, not cut off).
  vtkSMSourceProxy* readerProxy = vtkSMSourceProxy::SafeDownCast(reader->getProxy());
  double bounds[6];
  readerProxy->GetDataInformation()->GetBounds(bounds);
  int extent[6];
  readerProxy->GetDataInformation()->GetExtent(extent);
  double voxel = 1;
  for (int a = 0; a < 3; ++a)
    voxel *= (bounds[2 * a + 1] - bounds[2 * a]) / (extent[2 * a + 1] - extent[2 * a]);
  int volumes = 0, tips = 0;
  for (int i = 0; i < tree->topLevelItemCount(); ++i)
  {
    const QTreeWidgetItem* it = tree->topLevelItem(i);
    const double expectedVolume = it->text(2).toDouble() * voxel;
    volumes += std::fabs(it->text(3).toDouble() - expectedVolume) <= 0.05 + 1e-9 * expectedVolume;
    tips += it->toolTip(1) == it->text(1) &&
      it->toolTip(2) ==
        QString("%1 voxels, %2 mm\u00b3").arg(it->text(2)).arg(expectedVolume, 0, 'f', 1);
  }
  // Wide, the mm³ column is shown; at 300 px it may hide (the names keep ten characters),
  // the volume then in the voxel count's tooltip.
  widget.resize(400, 400);
  widget.show();
  app.processEvents();
  EXPECT(!tree->isColumnHidden(3) && tree->headerItem()->text(3) == QString::fromUtf8("mm\u00b3") &&
      volumes == 32 && tips == 32,
    "volume column at 400 px: %d of 32 right (voxel %g mm3), %d tooltips", volumes, voxel, tips);
  widget.resize(300, 400);
  app.processEvents();
  int right3 = 0;
  for (int c = 0; c < 4; ++c)
    right3 =
      std::max(right3, tree->header()->sectionViewportPosition(c) + tree->header()->sectionSize(c));
  EXPECT(right3 <= tree->viewport()->width() + 1,
    "at 300 px the columns end at %d px, beyond the %d px view (sections %d %d %d %d)", right3,
    tree->viewport()->width(), tree->header()->sectionSize(0), tree->header()->sectionSize(1),
    tree->header()->sectionSize(2), tree->header()->sectionSize(3));
  PanelFits(app, dc);
  // A width the user gives is there again in the next picker (and the next session).
  tree->header()->resizeSection(2, 77);
  {
    pqLabelPickerWidget again(proxy, proxy->GetProperty("Labels"));
    auto* tree2 = again.findChild<QTreeWidget*>("LabelTree");
    EXPECT(tree2 && tree2->header()->sectionSize(2) == 77 &&
        tree2->header()->sectionResizeMode(1) == QHeaderView::Stretch,
      "the voxel column's width is not remembered (%d)",
      tree2 ? tree2->header()->sectionSize(2) : -1);
  }
  core.settings()->remove(widthsKey);
  widget.hide();

  // Search, then All: only the two subthalamic nuclei.
  search->setText("subthalamic");
  int shown = 0;
  for (int i = 0; i < tree->topLevelItemCount(); ++i)
    shown += tree->topLevelItem(i)->isHidden() ? 0 : 1;
  EXPECT(shown == 2, "%d rows match 'subthalamic'", shown);
  widget.findChild<QPushButton*>("SelectAll")->click();
  QList<QVariant> picked = widget.labels();
  EXPECT(picked.size() == 2 && picked[0].toDouble() == 31 && picked[1].toDouble() == 32,
    "picked %d labels", int(picked.size()));
  widget.apply();
  vtkSMPropertyHelper labels(proxy, "Labels");
  EXPECT(
    labels.GetNumberOfElements() == 2 && labels.GetAsDouble(0) == 31 && labels.GetAsDouble(1) == 32,
    "Labels property has %u elements", labels.GetNumberOfElements());
  proxy->UpdateVTKObjects();
  vtkSMSourceProxy::SafeDownCast(proxy)->UpdatePipeline();
  vtkPVArrayInformation* range = dc->getProxy() ? vtkSMSourceProxy::SafeDownCast(proxy)
                                                    ->GetDataInformation()
                                                    ->GetCellDataInformation()
                                                    ->GetArrayInformation("BoundaryLabels")
                                                : nullptr;
  EXPECT(range && range->GetComponentRange(0)[0] >= 31 && range->GetComponentRange(0)[1] <= 32,
    "contouring extracted other labels than 31 and 32");

  // The search cleared shows everything again, the two checked; None clears the list.
  search->clear();
  shown = 0;
  for (int i = 0; i < tree->topLevelItemCount(); ++i)
    shown += tree->topLevelItem(i)->isHidden() ? 0 : 1;
  EXPECT(shown == 32, "%d rows after clearing the search", shown);
  int checked = 0;
  for (const QString& l : widget.listing().split('\n'))
    checked += l.endsWith("|1") ? 1 : 0;
  EXPECT(checked == 2, "%d checked after clearing the search", checked);
  widget.findChild<QPushButton*>("SelectNone")->click();
  EXPECT(widget.labels().isEmpty(), "None leaves labels checked");
  // A value the input does not have stays listed, checked.
  widget.setLabels({ 31.0, 99.0 });
  EXPECT(widget.listing().contains("99|(not in the input)|0|1"), "value 99 not kept");
  EXPECT(widget.labels().size() == 2, "two labels after setLabels");

  // Extract Material Surfaces: the same picker lists the labels of a mesh with triangle counts
  // equal to Material Mesh Check's.
  {
    pqPipelineSource* all = builder->createFilter("filters", "MultiMaterialDualContouring", reader);
    vtkSMPropertyHelper(all->getProxy(), "LabelNamesFile")
      .Set((data + "/cit168_labels_itksnap.txt").c_str());
    all->getProxy()->UpdateVTKObjects();
    pqPipelineSource* extract = builder->createFilter("filters", "ExtractMaterialSurfaces", all);
    pqPipelineSource* check = builder->createFilter("filters", "MaterialMeshCheck", all);
    vtkSMSourceProxy::SafeDownCast(check->getProxy())->UpdatePipeline();
    vtkSMSourceProxy::SafeDownCast(extract->getProxy())->UpdatePipeline();
    auto* table = vtkTable::SafeDownCast(
      vtkAlgorithm::SafeDownCast(check->getProxy()->GetClientSideObject())->GetOutputDataObject(0));
    std::map<int, long long> triangles;
    for (vtkIdType r = 0; table && r < table->GetNumberOfRows(); ++r)
      triangles[table->GetValueByName(r, "Label").ToInt()] =
        table->GetValueByName(r, "Triangles").ToLongLong();
    vtkSMProxy* ep = extract->getProxy();
    pqLabelPickerWidget picker(ep, ep->GetProperty("Labels"));
    auto* t = picker.findChild<QTreeWidget*>("LabelTree");
    const QStringList rows = picker.listing().split('\n', Qt::SkipEmptyParts);
    int same = 0;
    for (const QString& l : rows)
    {
      const QStringList f = l.split('|');
      same += f.size() == 4 && triangles.count(f[0].toInt()) &&
        triangles[f[0].toInt()] == f[2].toLongLong() &&
        f[1].toStdString() == expected[f[0].toInt()].first;
    }
    EXPECT(rows.size() == 32 && same == 32, "Extract Material Surfaces picker: %d rows, %d right",
      int(rows.size()), same);
    EXPECT(t && t->headerItem()->text(2) == "Triangles", "count column header");
  }

  if (mmtest::Failures())
  {
    std::printf("%d failure(s)\n", mmtest::Failures());
    return 1;
  }
  std::printf("label picker: 32 labels listed with names and counts; search, All, None and "
              "Apply work\n");
  return 0;
}
