/* strata C API: reconstruction of solids from parallel cross-section contours, for C,
   C#, Python (ctypes) and any language with a C foreign function interface.

   No exception crosses this interface; every function that can fail returns a
   strata_status, and strata_last_error() gives the message of the last failure in the
   calling thread. Objects are opaque handles, created and destroyed by the library.

     strata_contours* c = strata_contours_create();
     double square[] = {0, 0, 10, 0, 10, 10, 0, 10};        x0 y0 x1 y1 ...
     strata_contours_add_section(c, 0.0);
     strata_contours_add_contour(c, square, 4);
     strata_contours_add_section(c, 2.5);
     strata_contours_add_contour(c, square, 4);
     strata_options options;
     strata_options_init(&options);
     strata_result* r = NULL;
     if (strata_reconstruct(c, &options, &r) != STRATA_OK)
       fprintf(stderr, "%s\n", strata_last_error());
     ... strata_result_vertices(r), strata_result_triangles(r) ...
     strata_result_destroy(r);
     strata_contours_destroy(c);

   Thread safety: distinct handles may be used from distinct threads concurrently; one
   handle must not be used by two threads at once. */
#ifndef STRATA_H
#define STRATA_H

#include <stddef.h>
#include <stdint.h>

#include "strata/version.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum strata_status {
  STRATA_OK = 0,
  STRATA_INVALID_INPUT = 1,   /* the contours break an input rule (see strata.hpp) */
  STRATA_CANCELLED = 2,       /* the progress callback asked to stop */
  STRATA_INVALID_ARGUMENT = 3,/* a NULL handle, a contour with fewer than 3 points, ... */
  STRATA_OUT_OF_MEMORY = 4,
  STRATA_INTERNAL_ERROR = 5   /* a bug in strata */
} strata_status;

/* "MAJOR.MINOR.PATCH". */
const char* strata_version(void);

/* The message of the last call that failed in this thread ("" if none). Valid until the
   next failing call in this thread. */
const char* strata_last_error(void);

/* ---- Input ------------------------------------------------------------------------ */
typedef struct strata_contours strata_contours;

strata_contours* strata_contours_create(void); /* NULL if out of memory */
void strata_contours_destroy(strata_contours* contours); /* NULL is fine */
/* Starts a new section at height z; the following contours belong to it. */
strata_status strata_contours_add_section(strata_contours* contours, double z);
/* Adds a closed contour of n points (xy[2i], xy[2i+1]) to the last section. */
strata_status strata_contours_add_contour(strata_contours* contours, const double* xy, size_t n);
/* Reads a NUAGES .cnt file into a new handle (*out); NULL path or out is invalid. */
strata_status strata_contours_read_cnt(const char* path, strata_contours** out);

/* ---- Options ---------------------------------------------------------------------- */
/* Called with the fraction done (0..1) and the stage name; return non-zero to cancel. */
typedef int (*strata_progress_fn)(double fraction, const char* stage, void* user_data);

typedef struct strata_options {
  unsigned threads;         /* 0 = all cores (default); the result does not depend on it */
  int internal_points;      /* non-zero (default): points along external skeletons */
  int tetrahedra;           /* non-zero (default): keep the tetrahedra in the result */
  strata_progress_fn progress; /* NULL (default): no progress reports */
  void* user_data;          /* passed to progress */
} strata_options;

void strata_options_init(strata_options* options);

/* ---- Reconstruction --------------------------------------------------------------- */
typedef struct strata_result strata_result;

/* On success *out receives a new result (destroy it with strata_result_destroy). options
   may be NULL (defaults). */
strata_status strata_reconstruct(const strata_contours* contours, const strata_options* options,
                                 strata_result** out);
void strata_result_destroy(strata_result* result); /* NULL is fine */

/* The surface: vertex_count points as x y z triples, triangle_count triangles as three
   0-based vertex indices each, counter-clockwise seen from outside. The arrays live as
   long as the result. */
size_t strata_result_vertex_count(const strata_result* result);
const double* strata_result_vertices(const strata_result* result);
size_t strata_result_triangle_count(const strata_result* result);
const uint32_t* strata_result_triangles(const strata_result* result);

/* The tetrahedra (if options.tetrahedra): their own vertex array (x y z triples) and four
   0-based indices per tetrahedron, positively oriented. */
size_t strata_result_tet_vertex_count(const strata_result* result);
const double* strata_result_tet_vertices(const strata_result* result);
size_t strata_result_tet_count(const strata_result* result);
const uint32_t* strata_result_tets(const strata_result* result);

/* Statistics: input points, and points added by the method. */
size_t strata_result_input_points(const strata_result* result);
size_t strata_result_added_points(const strata_result* result);
/* Defects left by the repair: non-manifold vertices plus region triangles of the input
   sections that no tetrahedron covers. 0 when every promise of the surface holds. */
size_t strata_result_defects(const strata_result* result);

#ifdef __cplusplus
}
#endif

#endif /* STRATA_H */
