/* The C API used from C: a prism from two equal squares, an invalid contour, a cancelled
   run, and the version. Exit status 0 when every check passes. */
#include <stdio.h>
#include <string.h>

#include "strata/strata.h"

static int failures = 0;
#define CHECK(cond)                                                     \
  do {                                                                  \
    if (!(cond)) {                                                      \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                       \
    }                                                                   \
  } while (0)

static int cancel_at_once(double fraction, const char* stage, void* user) {
  (void)fraction;
  (void)stage;
  ++*(int*)user;
  return 1; /* stop */
}

static double signed_volume(const strata_result* r) {
  const double* v = strata_result_vertices(r);
  const uint32_t* t = strata_result_triangles(r);
  double six_v = 0.0;
  size_t i;
  for (i = 0; i < strata_result_triangle_count(r); ++i) {
    const double* a = v + 3 * t[3 * i];
    const double* b = v + 3 * t[3 * i + 1];
    const double* c = v + 3 * t[3 * i + 2];
    six_v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
             a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return six_v / 6.0;
}

/* Every directed edge of the surface appears once, and its reverse once: closed and
   consistently oriented (quadratic, fine for a small mesh). */
static int closed_and_oriented(const strata_result* r) {
  const uint32_t* t = strata_result_triangles(r);
  size_t n = strata_result_triangle_count(r), i, j;
  for (i = 0; i < 3 * n; ++i) {
    uint32_t a = t[i], b = t[i % 3 == 2 ? i - 2 : i + 1];
    int same = 0, reverse = 0;
    for (j = 0; j < 3 * n; ++j) {
      uint32_t c = t[j], d = t[j % 3 == 2 ? j - 2 : j + 1];
      if (c == a && d == b) ++same;
      if (c == b && d == a) ++reverse;
    }
    if (same != 1 || reverse != 1) return 0;
  }
  return 1;
}

int main(void) {
  const double square[] = {0, 0, 10, 0, 10, 10, 0, 10};
  const double two_points[] = {0, 0, 1, 1};
  strata_contours* c = strata_contours_create();
  strata_options options;
  strata_result* r = NULL;
  int calls = 0;

  CHECK(strcmp(strata_version(), STRATA_VERSION_STRING) == 0);
  CHECK(c != NULL);
  CHECK(strata_contours_add_contour(c, square, 4) == STRATA_INVALID_ARGUMENT); /* no section */
  CHECK(strata_contours_add_section(c, 0.0) == STRATA_OK);
  CHECK(strata_contours_add_contour(c, square, 4) == STRATA_OK);
  CHECK(strata_contours_add_section(c, 2.5) == STRATA_OK);
  CHECK(strata_contours_add_contour(c, square, 4) == STRATA_OK);

  strata_options_init(&options);
  options.threads = 1;
  CHECK(strata_reconstruct(c, &options, &r) == STRATA_OK);
  CHECK(r != NULL);
  if (r != NULL) {
    double volume = signed_volume(r);
    CHECK(strata_result_triangle_count(r) >= 12);
    CHECK(closed_and_oriented(r));
    CHECK(volume > 249.999 && volume < 250.001); /* the prism 10 x 10 x 2.5 */
    CHECK(strata_result_tet_count(r) >= 3);
    CHECK(strata_result_input_points(r) == 8);
    CHECK(strata_result_defects(r) == 0);
  }
  strata_result_destroy(r);
  r = NULL;

  options.progress = cancel_at_once;
  options.user_data = &calls;
  CHECK(strata_reconstruct(c, &options, &r) == STRATA_CANCELLED);
  CHECK(r == NULL);
  CHECK(calls == 1);
  CHECK(strstr(strata_last_error(), "cancel") != NULL);

  CHECK(strata_contours_add_contour(c, two_points, 2) == STRATA_OK);
  CHECK(strata_reconstruct(c, NULL, &r) == STRATA_INVALID_INPUT);
  CHECK(r == NULL);
  CHECK(strstr(strata_last_error(), "section 1") != NULL);
  fprintf(stderr, "invalid input reported as: %s\n", strata_last_error());

  CHECK(strata_reconstruct(NULL, NULL, &r) == STRATA_INVALID_ARGUMENT);
  strata_contours_destroy(c);
  strata_contours_destroy(NULL);
  strata_result_destroy(NULL);

  printf("%d passed, %d failed\n", failures == 0 ? 1 : 0, failures == 0 ? 0 : 1);
  return failures == 0 ? 0 : 1;
}
