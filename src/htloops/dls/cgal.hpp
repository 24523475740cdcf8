// The CGAL kernel the DLS engine uses: exact predicates, inexact constructions.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace htloops::dls {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using KPoint = Kernel::Point_3;
using KSegment = Kernel::Segment_3;
using KTriangle = Kernel::Triangle_3;

}  // namespace htloops::dls
