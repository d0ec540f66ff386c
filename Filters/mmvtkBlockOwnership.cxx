// SPDX-License-Identifier: BSD-3-Clause
// Which part of a distributed image piece is its own (see the header).
#include "mmvtkBlockOwnership.h"

#include <vtkDataSetAttributes.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>

#include <algorithm>
#include <cstdint>
#include <limits>

namespace mmvtk
{
// The box of non-ghost cells of an image piece (cell indices), or hi[0] < 0 if none.
void OwnedCellBox(const unsigned char* g, const int cdims[3], int lo[3], int hi[3])
{
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = std::numeric_limits<int>::max();
    hi[a] = -1;
  }
  auto ghost = [&](const int c[3])
  {
    return (g[c[0] + cdims[0] * (c[1] + int64_t(cdims[1]) * c[2])] &
             vtkDataSetAttributes::DUPLICATECELL) != 0;
  };
  const int mid[3] = { cdims[0] / 2, cdims[1] / 2, cdims[2] / 2 };
  if (!ghost(mid))
  {
    // Ghost layers wrap the owned box: walk from the middle cell along each axis.
    for (int a = 0; a < 3; ++a)
    {
      int c[3] = { mid[0], mid[1], mid[2] };
      for (c[a] = mid[a]; c[a] > 0; --c[a])
      {
        c[a] -= 1;
        const bool out = ghost(c);
        c[a] += 1;
        if (out)
          break;
      }
      lo[a] = c[a];
      for (c[a] = mid[a]; c[a] < cdims[a] - 1; ++c[a])
      {
        c[a] += 1;
        const bool out = ghost(c);
        c[a] -= 1;
        if (out)
          break;
      }
      hi[a] = c[a];
    }
    return;
  }
  // A piece whose middle is a ghost (thin pieces): the bounding box of its owned cells.
  for (int k = 0; k < cdims[2]; ++k)
    for (int j = 0; j < cdims[1]; ++j)
      for (int i = 0; i < cdims[0]; ++i)
      {
        const int c[3] = { i, j, k };
        if (ghost(c))
          continue;
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = std::min(lo[a], c[a]);
          hi[a] = std::max(hi[a], c[a]);
        }
      }
}

// Global grid index -> physical point (3 rows of 4); label samples at cell centres for cell
// labels.
void WorldPlacement(vtkImageData* input, bool cellLabels, double world[12])
{
  vtkMatrix4x4* m = input->GetIndexToPhysicalMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      world[4 * r + c] = m->GetElement(r, c);
    }
    if (cellLabels)
    {
      world[4 * r + 3] += 0.5 * (world[4 * r] + world[4 * r + 1] + world[4 * r + 2]);
    }
  }
}
}
