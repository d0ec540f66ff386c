// SPDX-License-Identifier: BSD-3-Clause
// Which part of a distributed image piece is its own: the box of its non-ghost cells (the
// cubes it emits, so that every cube of the whole image is contoured by exactly one rank),
// and the world placement of grid indices.
#ifndef mmvtkBlockOwnership_h
#define mmvtkBlockOwnership_h

class vtkImageData;

namespace mmvtk
{
// The box of non-ghost cells of an image piece (cell indices), or hi[0] < 0 if none.
void OwnedCellBox(const unsigned char* g, const int cdims[3], int lo[3], int hi[3]);

// Global grid index -> physical point (3 rows of 4); label samples at cell centres for cell
// labels.
void WorldPlacement(vtkImageData* input, bool cellLabels, double world[12]);
}

#endif
