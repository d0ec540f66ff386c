// SPDX-License-Identifier: BSD-3-Clause
#include "pqLabelColorsBehavior.h"
#include "pqLabelInventory.h"

#include <pqApplicationCore.h>
#include <pqDataRepresentation.h>
#include <pqOutputPort.h>
#include <pqPipelineSource.h>
#include <pqServerManagerModel.h>
#include <pqView.h>
#include <vtkDataObject.h>
#include <vtkPVArrayInformation.h>
#include <vtkPVDataInformation.h>
#include <vtkPVDataSetAttributesInformation.h>
#include <vtkSMPVRepresentationProxy.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>
#include <vtkSMTransferFunctionProxy.h>

#include <QVariant>

#include <algorithm>
#include <cstring>
#include <set>
#include <string>
#include <vector>

pqLabelColorsBehavior::pqLabelColorsBehavior(QObject* parent)
  : QObject(parent)
{
}

pqLabelColorsBehavior::~pqLabelColorsBehavior() = default;

void pqLabelColorsBehavior::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(model, &pqServerManagerModel::representationAdded, this,
    &pqLabelColorsBehavior::onRepresentationAdded);
}

void pqLabelColorsBehavior::shutdown() {}

namespace
{
/// Map Scalars off while the representation colours by LabelRGB (bytes as colours), and back
/// on when it is then coloured by another array (which may be bytes to map, e.g. uint8 labels).
void DirectColours(pqDataRepresentation* data)
{
  vtkSMProxy* proxy = data->getProxy();
  if (!proxy->GetProperty("MapScalars") || !proxy->GetProperty("ColorArrayName"))
  {
    return;
  }
  vtkSMPropertyHelper color(proxy, "ColorArrayName");
  const char* name = color.GetNumberOfElements() == 5 ? color.GetAsString(4) : nullptr;
  const bool rgb = name && std::strcmp(name, "LabelRGB") == 0;
  const bool ours = data->property("mmDirectColours").toBool();
  vtkSMPropertyHelper map(proxy, "MapScalars");
  if (rgb && map.GetAsInt() != 0)
  {
    map.Set(0);
    data->setProperty("mmDirectColours", true);
    proxy->UpdateVTKObjects();
  }
  else if (!rgb && ours)
  {
    map.Set(1);
    data->setProperty("mmDirectColours", false);
    proxy->UpdateVTKObjects();
  }
}

/// The structures of a legend: label values (as text), names and colours.
struct Structures
{
  std::vector<std::string> Annotations; // value, name, value, name, ...
  std::vector<double> Colors;           // r, g, b per structure
};

/// The label table of the first proxy up the Input chain that has a LabelInventory (the
/// contouring or Extract Material Surfaces: value, count, name, colour per line), keeping the
/// labels of the first non-empty Labels list met on the way and those within [low, high].
bool UpstreamStructures(vtkSMProxy* proxy, double low, double high, Structures& out)
{
  std::set<double> picked;
  for (int depth = 0; proxy && depth < 64; ++depth)
  {
    if (picked.empty() && proxy->GetProperty("Labels"))
    {
      vtkSMPropertyHelper labels(proxy, "Labels");
      for (unsigned int i = 0; i < labels.GetNumberOfElements(); ++i)
      {
        picked.insert(labels.GetAsDouble(i));
      }
    }
    pqLabelInventory inventory;
    if (ReadLabelInventory(proxy, inventory))
    {
      for (const pqLabelInventoryEntry& e : inventory.Entries)
      {
        const double value = e.Value.toDouble();
        if (!e.HasColor || value < low || value > high || (!picked.empty() && !picked.count(value)))
        {
          continue;
        }
        out.Annotations.push_back(e.Value.toStdString());
        out.Annotations.push_back(e.Name.toStdString());
        out.Colors.insert(out.Colors.end(), e.Color, e.Color + 3);
      }
      return !out.Annotations.empty();
    }
    vtkSMProperty* input = proxy->GetProperty("Input");
    proxy = input ? vtkSMPropertyHelper(input).GetAsProxy(0) : nullptr;
  }
  return false;
}

/// Above this many structures the legend gets a smaller font and the view's whole height.
constexpr size_t ManyStructures = 12;

/// Once per representation of a labelled mesh (BoundaryLabels on cells or points) that
/// ParaView shows in a solid colour or in LabelRGB (its default): colour it by the structure
/// (BoundaryLabels component 0) with a categorical colour map in the atlas colours, and show
/// the legend of the structures' names. A colouring the user chose is left alone.
void ShowStructures(pqDataRepresentation* data)
{
  vtkSMProxy* proxy = data->getProxy();
  vtkPVDataInformation* info = data->getInputDataInformation();
  pqPipelineSource* source = data->getInput();
  pqView* view = data->getView();
  if (data->property("mmStructures").toBool() || !info || !source || !view ||
    !proxy->GetProperty("ColorArrayName") || !proxy->GetProperty("LookupTable"))
  {
    return;
  }
  vtkSMPropertyHelper color(proxy, "ColorArrayName");
  const char* current = color.GetNumberOfElements() == 5 ? color.GetAsString(4) : nullptr;
  if (current && *current && std::strcmp(current, "LabelRGB") != 0)
  {
    return;
  }
  int association = vtkDataObject::FIELD_ASSOCIATION_CELLS;
  vtkPVArrayInformation* labels =
    info->GetCellDataInformation()->GetArrayInformation("BoundaryLabels");
  if (!labels)
  {
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
    labels = info->GetPointDataInformation()->GetArrayInformation("BoundaryLabels");
  }
  Structures structures;
  if (!labels || labels->GetNumberOfComponents() != 2 ||
    !UpstreamStructures(source->getProxy(), labels->GetComponentRange(0)[0],
      labels->GetComponentRange(0)[1], structures))
  {
    return;
  }
  data->setProperty("mmStructures", true);
  vtkSMPVRepresentationProxy::SetScalarColoring(proxy, "BoundaryLabels", association, 0);
  if (proxy->GetProperty("MapScalars"))
  {
    vtkSMPropertyHelper(proxy, "MapScalars").Set(1);
  }
  vtkSMProxy* lut = vtkSMPropertyHelper(proxy, "LookupTable").GetAsProxy();
  if (!lut)
  {
    return;
  }
  vtkSMPropertyHelper(lut, "IndexedLookup").Set(1); // "Interpret Values As Categories"
  vtkSMPropertyHelper(lut, "AnnotationsInitialized").Set(1);
  vtkSMPropertyHelper annotations(lut, "Annotations");
  annotations.SetNumberOfElements(static_cast<unsigned int>(structures.Annotations.size()));
  for (size_t i = 0; i < structures.Annotations.size(); ++i)
  {
    annotations.Set(static_cast<unsigned int>(i), structures.Annotations[i].c_str());
  }
  vtkSMPropertyHelper(lut, "IndexedColors")
    .Set(structures.Colors.data(), static_cast<unsigned int>(structures.Colors.size()));
  lut->UpdateVTKObjects();
  vtkSMPVRepresentationProxy::SetScalarBarVisibility(proxy, view->getProxy(), true);
  if (vtkSMProxy* bar =
        vtkSMTransferFunctionProxy::FindScalarBarRepresentation(lut, view->getProxy()))
  {
    vtkSMPropertyHelper(bar, "Title").Set("Structure");
    vtkSMPropertyHelper(bar, "ComponentTitle").Set("");
    // Many structures: a smaller font over the view's height, so that every name fits.
    const size_t n = structures.Annotations.size() / 2;
    if (n > ManyStructures)
    {
      vtkSMPropertyHelper(bar, "LabelFontSize").Set(n > 2 * ManyStructures ? 8 : 10);
      vtkSMPropertyHelper(bar, "TitleFontSize").Set(12);
      vtkSMPropertyHelper(bar, "ScalarBarLength").Set(0.95);
      vtkSMPropertyHelper(bar, "WindowLocation").Set("Upper Right Corner");
    }
    bar->UpdateVTKObjects();
  }
  proxy->UpdateVTKObjects();
  data->renderViewEventually();
}

/// At most this many structures are drawn by default in the convergence chart (the legend of
/// more no longer fits a chart of a few hundred pixels); the others are in the Series list.
constexpr size_t ChartSeries = 10;

/// Ten clearly distinct line colours (a qualitative palette in the manner of ColorBrewer's
/// Paired/Set1, dark enough on white).
constexpr double LineColors[ChartSeries][3] = { { 0.12, 0.47, 0.71 }, { 0.89, 0.10, 0.11 },
  { 0.20, 0.63, 0.17 }, { 1.00, 0.50, 0.00 }, { 0.42, 0.24, 0.60 }, { 0.65, 0.34, 0.16 },
  { 0.97, 0.51, 0.75 }, { 0.40, 0.40, 0.40 }, { 0.74, 0.74, 0.13 }, { 0.09, 0.75, 0.81 } };

/// Once per chart representation of the deformation's Convergence table: x = Time (the
/// iteration), the ChartSeries structures that moved most drawn in distinct colours (all of
/// them when there are no more), the others listed but hidden, and axis titles.
void ChartConvergence(pqDataRepresentation* data)
{
  vtkSMProxy* proxy = data->getProxy();
  pqView* view = data->getView();
  pqOutputPort* port = data->getOutputPortFromInput();
  // The table as the chart got it (at the view's time), not the port's last update.
  vtkPVDataInformation* info = data->getRepresentedDataInformation();
  if (data->property("mmChart").toBool() || !view || !port || !info ||
    std::strcmp(view->getProxy()->GetXMLName(), "XYChartView") != 0 || port->getPortNumber() != 1 ||
    std::strcmp(port->getSource()->getProxy()->GetXMLName(), "MultiMaterialSimplexDeformation") !=
      0 ||
    info->GetNumberOfRows() == 0 || !proxy->GetProperty("SeriesVisibility"))
  {
    return;
  }
  data->setProperty("mmChart", true);
  vtkPVDataSetAttributesInformation* rows = info->GetRowDataInformation();
  std::vector<std::pair<double, std::string>> series; // (largest value, column) per structure
  for (int i = 0; i < rows->GetNumberOfArrays(); ++i)
  {
    vtkPVArrayInformation* a = rows->GetArrayInformation(i);
    if (a->GetName() && std::strcmp(a->GetName(), "Time") != 0 && a->GetNumberOfComponents() == 1)
    {
      series.emplace_back(a->GetComponentRange(0)[1], a->GetName());
    }
  }
  std::stable_sort(series.begin(), series.end(),
    [](const std::pair<double, std::string>& a, const std::pair<double, std::string>& b)
    { return a.first > b.first; });
  // SeriesVisibility is name, 0/1 per series; SeriesLabel name, label; SeriesColor name, r, g, b.
  const size_t shown = std::min(series.size(), ChartSeries);
  vtkSMPropertyHelper visibility(proxy, "SeriesVisibility");
  vtkSMPropertyHelper colors(proxy, "SeriesColor");
  vtkSMPropertyHelper legend(proxy, "SeriesLabel"); // the structure's name, nothing appended
  visibility.SetNumberOfElements(static_cast<unsigned int>(2 * series.size()));
  legend.SetNumberOfElements(static_cast<unsigned int>(2 * series.size()));
  colors.SetNumberOfElements(static_cast<unsigned int>(4 * shown));
  for (size_t k = 0; k < series.size(); ++k)
  {
    const unsigned int v = static_cast<unsigned int>(2 * k);
    visibility.Set(v, series[k].second.c_str());
    visibility.Set(v + 1, k < shown ? "1" : "0");
    legend.Set(v, series[k].second.c_str());
    legend.Set(v + 1, series[k].second.c_str());
    if (k < shown)
    {
      const unsigned int c = static_cast<unsigned int>(4 * k);
      colors.Set(c, series[k].second.c_str());
      for (int j = 0; j < 3; ++j)
      {
        colors.Set(c + 1 + j, std::to_string(LineColors[k][j]).c_str());
      }
    }
  }
  vtkSMPropertyHelper(proxy, "UseIndexForXAxis").Set(0);
  vtkSMPropertyHelper(proxy, "XArrayName").Set("Time");
  proxy->UpdateVTKObjects();
  vtkSMProxy* chart = view->getProxy();
  auto title = [chart](const char* name, const std::string& text)
  {
    vtkSMPropertyHelper t(chart, name, /*quiet=*/true);
    if (chart->GetProperty(name) && (!t.GetAsString() || !*t.GetAsString()))
    {
      t.Set(text.c_str());
    }
  };
  title("LeftAxisTitle", "mean displacement per structure (mm)");
  title("BottomAxisTitle", "iteration");
  if (series.size() > ChartSeries)
  {
    title("ChartTitle",
      "The " + std::to_string(ChartSeries) + " structures that moved most, of " +
        std::to_string(series.size()) + " (the others: Series list)");
  }
  chart->UpdateVTKObjects();
  data->renderViewEventually();
}
}

void pqLabelColorsBehavior::onRepresentationAdded(pqRepresentation* representation)
{
  auto* data = qobject_cast<pqDataRepresentation*>(representation);
  if (!data)
  {
    return;
  }
  // ParaView picks the colouring (the active scalars, LabelRGB) after the representation is
  // registered: act when the colour array is set, and now in case it already is. The
  // structures' legend needs the data (its arrays): act when it arrives.
  QObject::connect(
    data, &pqDataRepresentation::colorArrayNameModified, data, [data]() { DirectColours(data); });
  QObject::connect(data, &pqDataRepresentation::dataUpdated, data,
    [data]()
    {
      ShowStructures(data);
      ChartConvergence(data);
    });
  DirectColours(data);
}
