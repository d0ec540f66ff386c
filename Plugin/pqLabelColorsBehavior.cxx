// SPDX-License-Identifier: BSD-3-Clause
#include "pqLabelColorsBehavior.h"

#include <pqApplicationCore.h>
#include <pqDataRepresentation.h>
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

#include <QStringList>
#include <QVariant>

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
}

namespace
{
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
    if (vtkSMProperty* info = proxy->GetProperty("LabelInventory"))
    {
      proxy->UpdatePropertyInformation(info);
      const char* text = vtkSMPropertyHelper(info).GetAsString();
      for (const QString& line : QString(text ? text : "").split('\n', Qt::SkipEmptyParts))
      {
        const QStringList f = line.split('\t');
        const QStringList rgb = f.size() >= 4 ? f[3].split(' ', Qt::SkipEmptyParts) : QStringList();
        const double value = f[0].toDouble();
        if (line.startsWith('#') || rgb.size() != 3 || value < low || value > high ||
          (!picked.empty() && !picked.count(value)))
        {
          continue;
        }
        out.Annotations.push_back(f[0].toStdString());
        out.Annotations.push_back(f[2].toStdString());
        for (const QString& c : rgb)
        {
          out.Colors.push_back(c.toDouble());
        }
      }
      return !out.Annotations.empty();
    }
    vtkSMProperty* input = proxy->GetProperty("Input");
    proxy = input ? vtkSMPropertyHelper(input).GetAsProxy(0) : nullptr;
  }
  return false;
}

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
    bar->UpdateVTKObjects();
  }
  proxy->UpdateVTKObjects();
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
  QObject::connect(
    data, &pqDataRepresentation::dataUpdated, data, [data]() { ShowStructures(data); });
  DirectColours(data);
}
