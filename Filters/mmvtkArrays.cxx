// SPDX-License-Identifier: BSD-3-Clause
// Array helpers of the VTK glue: global ids moved behind the other arrays (see the header).
#include "mmvtkArrays.h"
