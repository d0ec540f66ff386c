// SPDX-License-Identifier: BSD-3-Clause
#include "pqLabelColorsBehavior.h"

#include <pqApplicationCore.h>
#include <pqDataRepresentation.h>
#include <pqServerManagerModel.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>

#include <QVariant>

#include <cstring>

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

void pqLabelColorsBehavior::onRepresentationAdded(pqRepresentation* representation)
{
  auto* data = qobject_cast<pqDataRepresentation*>(representation);
  if (!data)
  {
    return;
  }
  // ParaView picks the colouring (the active scalars, LabelRGB) after the representation is
  // registered: act when the colour array is set, and now in case it already is.
  QObject::connect(
    data, &pqDataRepresentation::colorArrayNameModified, data, [data]() { DirectColours(data); });
  DirectColours(data);
}
