// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pqLabelInventory.h
 * @brief The client's reading of a proxy's LabelInventory information property.
 *
 * The contouring and Extract Material Surfaces list their input's labels for the GUI as text
 * (mmvtk::LabelInventory): an optional "#<what is counted>[<TAB><volume of one>]" line, then
 * per label "value<TAB>count<TAB>name<TAB>r g b". The label picker and the structure colours
 * both read it here.
 */
#ifndef pqLabelInventory_h
#define pqLabelInventory_h

#include <vtkSMProperty.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>

#include <QList>
#include <QString>
#include <QStringList>

struct pqLabelInventoryEntry
{
  QString Value, Count, Name;
  bool HasColor = false;
  double Color[3] = { 0, 0, 0 };
};

struct pqLabelInventory
{
  QString Counted = "Voxels"; // what the count column counts
  double Unit = 0;            // the volume of one counted item (a voxel); 0: none
  QList<pqLabelInventoryEntry> Entries;
};

/// Pulls proxy's LabelInventory and parses it; false if the proxy has none.
inline bool ReadLabelInventory(vtkSMProxy* proxy, pqLabelInventory& out)
{
  vtkSMProperty* info = proxy ? proxy->GetProperty("LabelInventory") : nullptr;
  if (!info)
  {
    return false;
  }
  proxy->UpdatePropertyInformation(info);
  const char* text = vtkSMPropertyHelper(info).GetAsString();
  for (const QString& line : QString(text ? text : "").split('\n', Qt::SkipEmptyParts))
  {
    if (line.startsWith('#'))
    {
      const QStringList head = line.mid(1).split('\t');
      out.Counted = head[0].trimmed();
      out.Unit = head.size() > 1 ? head[1].toDouble() : 0.0;
      continue;
    }
    const QStringList f = line.split('\t');
    if (f.size() < 4)
    {
      continue;
    }
    pqLabelInventoryEntry e;
    e.Value = f[0];
    e.Count = f[1];
    e.Name = f[2];
    const QStringList rgb = f[3].split(' ', Qt::SkipEmptyParts);
    e.HasColor = rgb.size() == 3;
    for (int k = 0; k < 3 && e.HasColor; ++k)
    {
      e.Color[k] = rgb[k].toDouble();
    }
    out.Entries.push_back(e);
  }
  return true;
}

#endif
