/* geometry.h - polygon geometry on unwrapped coordinates: area, perimeter, centroid,
 * second moments, convexity.  A ring is given as x[0..n-1], y[0..n-1], counter-clockwise. */
#ifndef EPI_GEOMETRY_H
#define EPI_GEOMETRY_H

/* Signed shoelace area (positive for CCW). */
double epi_polygon_area(const double *x, const double *y, int n);
double epi_polygon_perimeter(const double *x, const double *y, int n);
/* Area-weighted centroid; returns the signed area. */
double epi_polygon_centroid(const double *x, const double *y, int n, double *cx, double *cy);

/* Gradient of the centroid: dcx/dx_k, dcx/dy_k, dcy/dx_k, dcy/dy_k into the four arrays
 * (each of length n).  Returns the signed area. */
double epi_centroid_gradient(const double *x, const double *y, int n, double *dcx_dx,
                             double *dcx_dy, double *dcy_dx, double *dcy_dy);

/* Second-moment (inertia) tensor of the polygon area about its centroid, per unit area:
 * ixx = <(x-cx)^2>, iyy = <(y-cy)^2>, ixy = <(x-cx)(y-cy)>. */
void epi_polygon_moments(const double *x, const double *y, int n, double *ixx, double *iyy,
                         double *ixy);
/* Angle in (-pi/2, pi/2] of the long (principal) axis of the second-moment tensor, and the
 * aspect ratio sqrt(lambda_max/lambda_min) (1 for isotropic shapes). */
double epi_polygon_long_axis(const double *x, const double *y, int n, double *aspect);

/* Relative tolerance under which a turn counts as straight (see epi_polygon_is_convex). */
#define EPI_STRAIGHT_TOL 1e-12

/* 1 if the CCW ring is a convex polygon: every interior angle in (0, pi] (angle pi, a
 * straight vertex, is allowed; a spike of angle 0 is not) and it winds exactly once. */
int epi_polygon_is_convex(const double *x, const double *y, int n);

/* 1 if segments (a,b) and (c,d) cross or touch at a point that is not a shared endpoint. */
int epi_segments_cross(double ax, double ay, double bx, double by, double cx, double cy,
                       double dx, double dy);
/* 1 if the point is strictly inside the CCW convex polygon. */
int epi_point_in_convex(const double *x, const double *y, int n, double px, double py);

#endif
