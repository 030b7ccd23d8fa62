// Optimised serial vector operations: the same arithmetic, in the same order, as SUNDIALS'
// serial vector (see serial_vector_ops.h), so that a run's results do not change.

#include "serial_vector_ops.h"

#include <cmath>

#include <nvector/nvector_serial.h>

namespace ergon::solver {

namespace {

// The length and data of a serial vector.
sunindextype lengthOf(N_Vector v) {
  return NV_LENGTH_S(v);
}
double* dataOf(N_Vector v) {
  return NV_DATA_S(v);
}

// z = a x + b y, with SUNDIALS' special cases (each rounds as SUNDIALS rounds it: a sum
// with a unit coefficient has no multiplication, a = b is a (x + y), a = -b is a (x - y)).
void linearSum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const sunindextype n = lengthOf(z);
  const double* xd = dataOf(x);
  const double* yd = dataOf(y);
  double* zd = dataOf(z);
  // In place: y += a x, or x += b y.
  if (b == 1.0 && z == y) {
    if (a == 1.0) {
      for (sunindextype i = 0; i < n; ++i)
        zd[i] += xd[i];
    } else if (a == -1.0) {
      for (sunindextype i = 0; i < n; ++i)
        zd[i] -= xd[i];
    } else {
      for (sunindextype i = 0; i < n; ++i)
        zd[i] += a * xd[i];
    }
    return;
  }
  if (a == 1.0 && z == x) {
    if (b == 1.0) {
      for (sunindextype i = 0; i < n; ++i)
        zd[i] += yd[i];
    } else if (b == -1.0) {
      for (sunindextype i = 0; i < n; ++i)
        zd[i] -= yd[i];
    } else {
      for (sunindextype i = 0; i < n; ++i)
        zd[i] += b * yd[i];
    }
    return;
  }
  // Unit coefficients: sums and differences.
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i)
      zd[i] = xd[i] + yd[i];
    return;
  }
  if (a == 1.0 && b == -1.0) {
    for (sunindextype i = 0; i < n; ++i)
      zd[i] = xd[i] - yd[i];
    return;
  }
  if (a == -1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i)
      zd[i] = yd[i] - xd[i];
    return;
  }
  // One unit coefficient: c v + w, or c v - w.
  if (a == 1.0 || b == 1.0) {
    const double c = a == 1.0 ? b : a;
    const double* v = a == 1.0 ? yd : xd;
    const double* w = a == 1.0 ? xd : yd;
    for (sunindextype i = 0; i < n; ++i)
      zd[i] = c * v[i] + w[i];
    return;
  }
  if (a == -1.0 || b == -1.0) {
    const double c = a == -1.0 ? b : a;
    const double* v = a == -1.0 ? yd : xd;
    const double* w = a == -1.0 ? xd : yd;
    for (sunindextype i = 0; i < n; ++i)
      zd[i] = c * v[i] - w[i];
    return;
  }
  // Equal or opposite coefficients: one multiplication.
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i)
      zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    for (sunindextype i = 0; i < n; ++i)
      zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  for (sunindextype i = 0; i < n; ++i)
    zd[i] = a * xd[i] + b * yd[i];
}

// z = c (every entry).
void setConstant(double c, N_Vector z) {
  const sunindextype n = lengthOf(z);
  double* zd = dataOf(z);
  for (sunindextype i = 0; i < n; ++i)
    zd[i] = c;
}

// z = x .* y and z = x ./ y.
void product(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = lengthOf(z);
  const double* xd = dataOf(x);
  const double* yd = dataOf(y);
  double* zd = dataOf(z);
  for (sunindextype i = 0; i < n; ++i)
    zd[i] = xd[i] * yd[i];
}
void quotient(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = lengthOf(z);
  const double* xd = dataOf(x);
  const double* yd = dataOf(y);
  double* zd = dataOf(z);
  for (sunindextype i = 0; i < n; ++i)
    zd[i] = xd[i] / yd[i];
}

// z = c x (a copy for c = 1, a negation for c = -1).
void scale(double c, N_Vector x, N_Vector z) {
  const sunindextype n = lengthOf(z);
  const double* xd = dataOf(x);
  double* zd = dataOf(z);
  if (z == x) {
    for (sunindextype i = 0; i < n; ++i)
      zd[i] *= c;
  } else if (c == 1.0) {
    for (sunindextype i = 0; i < n; ++i)
      zd[i] = xd[i];
  } else if (c == -1.0) {
    for (sunindextype i = 0; i < n; ++i)
      zd[i] = -xd[i];
  } else {
    for (sunindextype i = 0; i < n; ++i)
      zd[i] = c * xd[i];
  }
}

// z = |x|, z = 1 ./ x, z = x + b.
void absolute(N_Vector x, N_Vector z) {
  const sunindextype n = lengthOf(z);
  const double* xd = dataOf(x);
  double* zd = dataOf(z);
  for (sunindextype i = 0; i < n; ++i)
    zd[i] = std::fabs(xd[i]);
}
void inverse(N_Vector x, N_Vector z) {
  const sunindextype n = lengthOf(z);
  const double* xd = dataOf(x);
  double* zd = dataOf(z);
  for (sunindextype i = 0; i < n; ++i)
    zd[i] = 1.0 / xd[i];
}
void addConstant(N_Vector x, double b, N_Vector z) {
  const sunindextype n = lengthOf(z);
  const double* xd = dataOf(x);
  double* zd = dataOf(z);
  for (sunindextype i = 0; i < n; ++i)
    zd[i] = xd[i] + b;
}

// Reductions, summed in index order as SUNDIALS sums them.
double dotProduct(N_Vector x, N_Vector y) {
  const sunindextype n = lengthOf(x);
  const double* xd = dataOf(x);
  const double* yd = dataOf(y);
  double sum = 0.0;
  for (sunindextype i = 0; i < n; ++i)
    sum += xd[i] * yd[i];
  return sum;
}
double maxNorm(N_Vector x) {
  const sunindextype n = lengthOf(x);
  const double* xd = dataOf(x);
  double largest = 0.0;
  for (sunindextype i = 0; i < n; ++i)
    if (std::fabs(xd[i]) > largest) largest = std::fabs(xd[i]);
  return largest;
}
double weightedSquareSum(N_Vector x, N_Vector w) {
  const sunindextype n = lengthOf(x);
  const double* xd = dataOf(x);
  const double* wd = dataOf(w);
  double sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}
double weightedSquareSumMasked(N_Vector x, N_Vector w, N_Vector id) {
  const sunindextype n = lengthOf(x);
  const double* xd = dataOf(x);
  const double* wd = dataOf(w);
  const double* idd = dataOf(id);
  double sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    if (idd[i] > 0.0) {
      const double p = xd[i] * wd[i];
      sum += p * p;
    }
  }
  return sum;
}
double weightedRmsNorm(N_Vector x, N_Vector w) {
  return std::sqrt(weightedSquareSum(x, w) / static_cast<double>(lengthOf(x)));
}
double weightedRmsNormMasked(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weightedSquareSumMasked(x, w, id) / static_cast<double>(lengthOf(x)));
}
double minimum(N_Vector x) {
  const sunindextype n = lengthOf(x);
  const double* xd = dataOf(x);
  double smallest = xd[0];
  for (sunindextype i = 1; i < n; ++i)
    if (xd[i] < smallest) smallest = xd[i];
  return smallest;
}

}  // namespace

// The standard operations IDA's steps use; the rest stay SUNDIALS'.
void useOptimisedSerialOperations(N_Vector vector) {
  N_Vector_Ops ops = vector->ops;
  ops->nvlinearsum = linearSum;
  ops->nvconst = setConstant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = addConstant;
  ops->nvdotprod = dotProduct;
  ops->nvdotprodlocal = dotProduct;
  ops->nvmaxnorm = maxNorm;
  ops->nvmaxnormlocal = maxNorm;
  ops->nvwrmsnorm = weightedRmsNorm;
  ops->nvwrmsnormmask = weightedRmsNormMasked;
  ops->nvwsqrsumlocal = weightedSquareSum;
  ops->nvwsqrsummasklocal = weightedSquareSumMasked;
  ops->nvmin = minimum;
  ops->nvminlocal = minimum;
}

}  // namespace ergon::solver
