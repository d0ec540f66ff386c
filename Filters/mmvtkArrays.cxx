// SPDX-License-Identifier: BSD-3-Clause
// Array helpers of the VTK glue: global ids moved behind the other arrays (see the header).
#include "mmvtkArrays.h"

namespace mmvtk
{
void GlobalIdsLast(vtkDataSetAttributes* attributes)
{
  const vtkSmartPointer<vtkDataArray> ids = attributes->GetGlobalIds();
  const int n = attributes->GetNumberOfArrays();
  if (!ids || attributes->GetAbstractArray(n - 1) == ids.Get())
  {
    return;
  }
  for (int i = 0; i < n; ++i)
  {
    if (attributes->GetAbstractArray(i) == ids.Get())
    {
      attributes->RemoveArray(i);
      break;
    }
  }
  attributes->SetGlobalIds(ids); // appended: the last array
}

void GlobalIdsLast(vtkDataSet* output)
{
  GlobalIdsLast(output->GetPointData());
  GlobalIdsLast(output->GetCellData());
}
}
