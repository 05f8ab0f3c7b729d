// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Umbrella header of the Symmetry_detection package.

#ifndef CGAL_SYMMETRY_DETECTION_H
#define CGAL_SYMMETRY_DETECTION_H

#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/Euler_angle_map.h>
#include <CGAL/Symmetry_detection/adjoint.h>
#include <CGAL/Symmetry_detection/Orbit_projection.h>
#include <CGAL/Symmetry_detection/Adjoint_invariant_metric.h>
#include <CGAL/Symmetry_detection/Weighted_euclidean_metric.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/Symmetry_detection/Sample_set.h>
#include <CGAL/Symmetry_detection/sample_surface.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/Symmetry_kind.h>
#include <CGAL/Symmetry_detection/Detection_statistics.h>
#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/extract_symmetries.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/Orbit_kind.h>
#include <CGAL/Symmetry_detection/Orbit.h>
#include <CGAL/Symmetry_detection/Orbit_ransac.h>
#include <CGAL/Symmetry_detection/detect_orbits.h>
#include <CGAL/Symmetry_detection/Symmetry_group.h>
#include <CGAL/Symmetry_detection/find_symmetry_group.h>
#include <CGAL/Symmetry_detection/orient_normals.h>
#include <CGAL/Symmetry_detection/write_regions_PLY.h>
#include <CGAL/Symmetry_detection/write_report_SVG.h>

#endif // CGAL_SYMMETRY_DETECTION_H
