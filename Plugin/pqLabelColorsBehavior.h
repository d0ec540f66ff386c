// SPDX-License-Identifier: BSD-3-Clause
/**
 * pqLabelColorsBehavior: in the GUI, a labelled mesh shows in its atlas colours when it is shown.
 *
 * Multi-Material Dual Contouring (and every filter that passes its cell data on) writes the cell
 * array LabelRGB, each triangle's structure colour as bytes, as the active cell scalars; ParaView
 * then colours by it, but maps the bytes through a colour map. This behaviour turns Map Scalars
 * off whenever a representation is coloured by LabelRGB, so the bytes are the colours.
 *
 * Better still, when the mesh's labels can be named (a contouring or Extract Material Surfaces
 * up its pipeline knows them, from the label names), the representation is coloured by the
 * structure (BoundaryLabels component 0, on cells for triangle meshes and on points for simplex
 * meshes: the deformation at every time step too) through a categorical colour map in the atlas
 * colours, and the view shows the legend of the structures present, by name. This is done once
 * per representation, and only over ParaView's default colouring: a colouring the user chose
 * stays.
 *
 * The deformation's Convergence table in a Line Chart view: x is the iteration (Time), the ten
 * structures that moved most are drawn in ten distinct colours (all of them when there are no
 * more; the others stay in the Series list, hidden), the axes get titles and, when structures
 * are hidden, the chart's title says how many there are.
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
