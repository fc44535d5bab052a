/* The one dispatch of the RPY product methods, shared by fix rotne/prager
 * and the C API (rpy_capi.cpp), with one numbering. */

#ifndef GRANULAR_AVALANCHES_RPY_METHOD_H
#define GRANULAR_AVALANCHES_RPY_METHOD_H

#include "rpy_products.h"
#include "rpy_tree.h"

namespace RPY {

// The numbers are the C API's method argument.
enum Method : int {
  DIRECT = 0,    // every pair, by rows
  TREE = 1,      // free space, Barnes-Hut opening angle theta (parameter)
  CUTOFF = 2,    // above the wall, pairs within rc (parameter) on a cell grid
};

// v_rows[k] = (M f)_i for i = rows[k]; parameter is theta (TREE) or rc (CUTOFF).
inline void product(System s, Method method, double parameter, const int *rows, int count, double *v)
{
  switch (method) {
    case TREE: {
      const Tree tree(s, parameter);
      tree.product_list(rows, count, v);
      break;
    }
    case CUTOFF:
      s.cutoff = parameter;
      product_list(s, rows, count, v);
      break;
    case DIRECT:
      s.cutoff = 0.0;
      product_list(s, rows, count, v);
      break;
  }
}

}    // namespace RPY

#endif
