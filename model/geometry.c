#include "geometry.h"

#include <math.h>

double epi_polygon_area(const double *x, const double *y, int n)
{
  double a = 0.0;
  for (int i = 0, j = n - 1; i < n; j = i++) a += x[j] * y[i] - x[i] * y[j];
  return 0.5 * a;
}

double epi_polygon_perimeter(const double *x, const double *y, int n)
{
  double p = 0.0;
  for (int i = 0, j = n - 1; i < n; j = i++) p += hypot(x[i] - x[j], y[i] - y[j]);
  return p;
}

double epi_polygon_centroid(const double *x, const double *y, int n, double *cx, double *cy)
{
  /* Shift to the first vertex so that large absolute coordinates do not cost precision. */
  double a = 0.0, sx = 0.0, sy = 0.0;
  const double x0 = x[0], y0 = y[0];
  for (int i = 1; i + 1 < n; i++) {
    double xi = x[i] - x0, yi = y[i] - y0, xj = x[i + 1] - x0, yj = y[i + 1] - y0;
    double cr = xi * yj - xj * yi;
    a += cr;
    sx += (xi + xj) * cr;
    sy += (yi + yj) * cr;
  }
  a *= 0.5;
  if (a != 0.0) {
    *cx = x0 + sx / (6.0 * a);
    *cy = y0 + sy / (6.0 * a);
  } else {
    *cx = x0;
    *cy = y0;
  }
  return a;
}

void epi_polygon_moments(const double *x, const double *y, int n, double *ixx, double *iyy,
                         double *ixy)
{
  double cx, cy;
  double a = epi_polygon_centroid(x, y, n, &cx, &cy);
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int i = 0; i < n; i++) {
    int j = (i + 1) % n;
    double xi = x[i] - cx, yi = y[i] - cy, xj = x[j] - cx, yj = y[j] - cy;
    double cr = xi * yj - xj * yi;
    sxx += (xi * xi + xi * xj + xj * xj) * cr;
    syy += (yi * yi + yi * yj + yj * yj) * cr;
    sxy += (xi * yj + 2.0 * xi * yi + 2.0 * xj * yj + xj * yi) * cr;
  }
  if (a == 0.0) {
    *ixx = *iyy = *ixy = 0.0;
    return;
  }
  *ixx = sxx / (12.0 * a);
  *iyy = syy / (12.0 * a);
  *ixy = sxy / (24.0 * a);
}

double epi_polygon_long_axis(const double *x, const double *y, int n, double *aspect)
{
  double ixx, iyy, ixy;
  epi_polygon_moments(x, y, n, &ixx, &iyy, &ixy);
  double tr = 0.5 * (ixx + iyy), dif = 0.5 * (ixx - iyy);
  double rad = sqrt(dif * dif + ixy * ixy);
  double lmax = tr + rad, lmin = tr - rad;
  if (aspect) *aspect = (lmin > 0.0) ? sqrt(lmax / lmin) : INFINITY;
  return 0.5 * atan2(2.0 * ixy, ixx - iyy);
}

int epi_polygon_is_convex(const double *x, const double *y, int n)
{
  if (n < 3) return 0;
  int up_crossings = 0;
  for (int i = 0; i < n; i++) {
    int j = (i + 1) % n, k = (i + 2) % n;
    double ex = x[j] - x[i], ey = y[j] - y[i];
    double fx = x[k] - x[j], fy = y[k] - y[j];
    double cr = ex * fy - ey * fx, dot = ex * fx + ey * fy;
    /* A straight vertex (angle pi) is allowed; it must not turn into a reflex one by the
     * rounding of a different unwrapping, hence the relative tolerance. */
    double tol = EPI_STRAIGHT_TOL * (ex * ex + ey * ey + fx * fx + fy * fy);
    if (cr < -tol) return 0;
    if (cr <= tol && dot <= 0.0) return 0; /* spike or repeated vertex */
    /* With every turn to the left and below pi, the edge direction crosses the +x axis
     * upwards once per winding. */
    if (ey < 0.0 && fy >= 0.0) up_crossings++;
  }
  return up_crossings == 1;
}

static inline double orient(double ax, double ay, double bx, double by, double cx, double cy)
{
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

int epi_segments_cross(double ax, double ay, double bx, double by, double cx, double cy,
                       double dx, double dy)
{
  double d1 = orient(cx, cy, dx, dy, ax, ay), d2 = orient(cx, cy, dx, dy, bx, by);
  double d3 = orient(ax, ay, bx, by, cx, cy), d4 = orient(ax, ay, bx, by, dx, dy);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return 1;
  return 0;
}

int epi_point_in_convex(const double *x, const double *y, int n, double px, double py)
{
  for (int i = 0, j = n - 1; i < n; j = i++)
    if (orient(x[j], y[j], x[i], y[i], px, py) <= 0.0) return 0;
  return 1;
}

double epi_centroid_gradient(const double *x, const double *y, int n, double *dcx_dx,
                             double *dcx_dy, double *dcy_dx, double *dcy_dy)
{
  /* C = S / (6 a) with S_x = sum (x_i + x_{i+1}) w_i, S_y = sum (y_i + y_{i+1}) w_i,
   * w_i = x_i y_{i+1} - x_{i+1} y_i, a = sum w_i / 2.  Coordinates are shifted to the first
   * vertex (translation leaves dC/dr unchanged) to keep the products small. */
  const double x0 = x[0], y0 = y[0];
#define X(i) (x[(i)] - x0)
#define Y(i) (y[(i)] - y0)
  double a = 0.0, sx = 0.0, sy = 0.0;
  for (int i = 0; i < n; i++) {
    int j = (i + 1) % n;
    double w = X(i) * Y(j) - X(j) * Y(i);
    a += w;
    sx += (X(i) + X(j)) * w;
    sy += (Y(i) + Y(j)) * w;
  }
  a *= 0.5;
  if (a == 0.0) {
    for (int k = 0; k < n; k++) dcx_dx[k] = dcx_dy[k] = dcy_dx[k] = dcy_dy[k] = 0.0;
    return 0.0;
  }
  double cx = sx / (6.0 * a), cy = sy / (6.0 * a); /* shifted frame */
  for (int k = 0; k < n; k++) {
    int kp = (k + 1) % n, km = (k + n - 1) % n;
    double xk = X(k), yk = Y(k), xp = X(kp), yp = Y(kp), xm = X(km), ym = Y(km);
    double wk = xk * yp - xp * yk;  /* w_k   (edge k -> k+1) */
    double wm = xm * yk - xk * ym;  /* w_{k-1} (edge k-1 -> k) */
    double dsx_dx = wk + (xk + xp) * yp + wm - (xm + xk) * ym;
    double dsx_dy = -(xk + xp) * xp + (xm + xk) * xm;
    double dsy_dx = (yk + yp) * yp - (ym + yk) * ym;
    double dsy_dy = wk - (yk + yp) * xp + wm + (ym + yk) * xm;
    double da_dx = 0.5 * (yp - ym), da_dy = 0.5 * (xm - xp);
    /* dC/dr = (dS/dr - 6 C da/dr) / (6 a) */
    dcx_dx[k] = (dsx_dx - 6.0 * cx * da_dx) / (6.0 * a);
    dcx_dy[k] = (dsx_dy - 6.0 * cx * da_dy) / (6.0 * a);
    dcy_dx[k] = (dsy_dx - 6.0 * cy * da_dx) / (6.0 * a);
    dcy_dy[k] = (dsy_dy - 6.0 * cy * da_dy) / (6.0 * a);
  }
#undef X
#undef Y
  return a;
}
