// SPDX-License-Identifier: MIT
/* The embedding test's renderer: links the vendored runtime and calls it. */
#include <fpo/fpo.h>
#include <stdio.h>
#include <string.h>

int main(void) {
  if (strcmp(fpo_version(), FPO_VERSION_STRING) != 0) {
    fprintf(stderr, "header %s, library %s\n", FPO_VERSION_STRING, fpo_version());
    return 1;
  }
  const double points[4] = {0.25, 0.25, 0.75, 0.75};
  fpo_quality quality;
  if (fpo_measure(points, 2, &quality, NULL) != FPO_OK) return 1;
  printf("embedded fpo-tiles %s: d_min %.6f\n", fpo_version(), quality.d_min);
  return 0;
}
