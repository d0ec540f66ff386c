// SPDX-License-Identifier: BSD-3-Clause
/**
 * pqLabelColorsBehavior: in the GUI, a labelled mesh shows in its atlas colours when it is shown.
 *
 * Multi-Material Dual Contouring (and every filter that passes its cell data on) writes the cell
 * array LabelRGB, each triangle's structure colour as bytes, as the active cell scalars; ParaView
 * then colours by it, but maps the bytes through a colour map. This behaviour turns Map Scalars
 * off whenever a representation is coloured by LabelRGB, so the bytes are the colours.
 */
#ifndef pqLabelColorsBehavior_h
#define pqLabelColorsBehavior_h

#include <QObject>

class pqRepresentation;

class pqLabelColorsBehavior : public QObject
{
  Q_OBJECT

public:
  explicit pqLabelColorsBehavior(QObject* parent = nullptr);
  ~pqLabelColorsBehavior() override;
  void startup();
  void shutdown();

private Q_SLOTS:
  void onRepresentationAdded(pqRepresentation* representation);
};

#endif
