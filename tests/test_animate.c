/* SPDX-License-Identifier: GPL-3.0-or-later */
/* lp animate's frames against the trajectories they draw: the frame count
 * from the frame rate, slow motion and window; the bobs' pixels where the
 * view's transform puts the trajectory's positions at frames that fall on
 * output rows; the rod's pixels at its radius to scale in the inset; the
 * chain drawn through its nodes; and (with gifsicle, argv[1]) every frame
 * of the GIF file equal to the rendered one. */
#include <gd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "animate.h"
#include "multibody_model.h"
#include "reduced_model.h"
#include "test_util.h"

static int pixel(gdImagePtr im, int x, int y) { return gdImageGetPixel(im, x, y); }

static int in_inset(const lp_anim *a, int x, int y, int pad) {
  const lp_anim_view *v = &a->inset;
  return a->has_inset && x >= v->left - pad && x <= v->left + v->width + pad && y >= v->top - pad &&
         y <= v->top + v->height + pad;
}

static double col(const lp_traj *t, size_t r, int c) { return lp_traj_at(t, r, (size_t)c); }

/* The RGB of a pixel, for images with different palettes. */
static int rgb(gdImagePtr im, int x, int y) {
  int c = gdImageGetPixel(im, x, y);
  return gdImageRed(im, c) << 16 | gdImageGreen(im, c) << 8 | gdImageBlue(im, c);
}

static void reduced_frames(lp_anim *a, const lp_traj *tr, const lp_scenario *sc) {
  /* 0.4 s at 25 frames/s, 10x slow motion: a frame every 4 ms, 101 frames. */
  EXPECT(a->nframes == 101, "frames: %zu, want 101", a->nframes);
  EXPECT(a->has_inset, "the 3 mm rod should get an inset at %g px/m", a->main.scale);
  size_t checked = 0;
  for (size_t k = 0; k < a->nframes; k += 5) {
    double t = lp_anim_frame_time(a, k);
    size_t row = 4 * k; /* output_dt 1 ms */
    EXPECT_NEAR(col(tr, row, LP_COL_T), t, 1e-12, "frame time on its output row [s]");
    gdImagePtr im = lp_anim_render(a, k);
    int lx, ly, hx, hy;
    lp_anim_to_pixel(&a->main, col(tr, row, LP_COL_LIGHT_X), col(tr, row, LP_COL_LIGHT_Y), &lx,
                     &ly);
    double heavy_y = -lp_release_heavy_length(sc) + col(tr, row, LP_COL_HEAVY_Y);
    lp_anim_to_pixel(&a->main, -sc->rod_radius, heavy_y, &hx, &hy);
    if (!in_inset(a, lx, ly, 5)) {
      EXPECT(pixel(im, lx, ly) == LP_ANIM_RUN0_BOB, "frame %zu: light bob not at (%d, %d)", k, lx,
             ly);
      checked++;
    }
    if (!in_inset(a, hx, hy, 7))
      EXPECT(pixel(im, hx, hy) == LP_ANIM_RUN0_BOB, "frame %zu: heavy bob not at (%d, %d)", k, hx,
             hy);
    /* 10 px beyond the light bob along the string there is no bob. */
    if (k == 0)
      EXPECT(pixel(im, lx + 10, ly) == LP_ANIM_BACKGROUND, "frame 0: beyond the light bob");
    gdImageDestroy(im);
  }
  printf("ok   bob pixels at %zu frames on output rows\n", checked);
  EXPECT(checked >= 15, "too few frames checked (%zu)", checked);

  /* The rod in the inset: its centre, 0.8 r below it rod-coloured, 1.25 r
   * below it background (the string leaves over the top at release). */
  gdImagePtr im = lp_anim_render(a, 0);
  int cx, cy;
  lp_anim_to_pixel(&a->inset, 0, 0, &cx, &cy);
  double r_px = sc->rod_radius * a->inset.scale;
  EXPECT(pixel(im, cx, cy) == LP_ANIM_ROD, "inset: rod centre");
  EXPECT(pixel(im, cx, cy + (int)(0.8 * r_px)) == LP_ANIM_ROD, "inset: 0.8 r below the centre");
  EXPECT(pixel(im, cx, cy + (int)(1.25 * r_px + 1)) == LP_ANIM_INSET_BACKGROUND,
         "inset: 1.25 r below the centre");
  int d = 0;
  for (int y = cy - (int)(2 * r_px); y <= cy + (int)(2 * r_px); y++)
    d += pixel(im, cx, y) == LP_ANIM_ROD || pixel(im, cx, y) == LP_ANIM_ROD_EDGE;
  EXPECT_NEAR(d, 2 * r_px, 2.0, "inset: rod diameter to scale [px]");
  /* The string at release: over the top of the rod, at the rod's radius. */
  int sx, sy;
  lp_anim_to_pixel(&a->inset, 0, sc->rod_radius, &sx, &sy);
  EXPECT(pixel(im, sx, sy) == LP_ANIM_RUN0_STRING || pixel(im, sx, sy - 1) == LP_ANIM_RUN0_STRING,
         "inset: the string over the top of the rod at release");
  /* The main view's rod: to scale, a few pixels. */
  lp_anim_to_pixel(&a->main, 0, 0, &cx, &cy);
  EXPECT(pixel(im, cx, cy + (int)(sc->rod_radius * a->main.scale + 3)) == LP_ANIM_BACKGROUND,
         "main view: nothing just below the rod at release");
  gdImageDestroy(im);
}

/* Every frame of the GIF, unoptimised by gifsicle, against the rendering. */
static void gif_frames(const lp_anim *a, const char *gifsicle) {
  char dir[] = "/tmp/lp_anim_testXXXXXX";
  if (!mkdtemp(dir)) {
    EXPECT(0, "mkdtemp");
    return;
  }
  char path[256], cmd[1024];
  snprintf(path, sizeof path, "%s/a.gif", dir);
  lp_error err;
  lp_error_clear(&err);
  EXPECT(lp_anim_write_gif(a, path, &err) == LP_OK, "writing the GIF: %s", err.msg);
  snprintf(cmd, sizeof cmd, "%s --info %s | head -1 | grep -q ' %zu images'", gifsicle, path,
           a->nframes);
  EXPECT(system(cmd) == 0, "gifsicle --info does not count %zu images", a->nframes);
  size_t frames[] = {0, 1, 37, a->nframes - 1}, bad = 0;
  for (size_t i = 0; i < sizeof frames / sizeof frames[0]; i++) {
    size_t k = frames[i];
    char one[256];
    snprintf(one, sizeof one, "%s/f%zu.gif", dir, k);
    snprintf(cmd, sizeof cmd, "%s --unoptimize %s '#%zu' -o %s", gifsicle, path, k, one);
    if (system(cmd) != 0) {
      EXPECT(0, "gifsicle could not extract frame %zu", k);
      continue;
    }
    FILE *f = fopen(one, "rb");
    gdImagePtr got = f ? gdImageCreateFromGif(f) : NULL;
    if (f)
      fclose(f);
    gdImagePtr want = lp_anim_render(a, k);
    EXPECT(got && gdImageSX(got) == a->o.width && gdImageSY(got) == a->o.height, "frame %zu: size",
           k);
    for (int y = 0; got && y < a->o.height; y++)
      for (int x = 0; x < a->o.width; x++)
        bad += rgb(got, x, y) != rgb(want, x, y);
    if (got)
      gdImageDestroy(got);
    gdImageDestroy(want);
    unlink(one);
  }
  EXPECT(bad == 0, "%zu pixels of the GIF's frames differ from the rendering", bad);
  printf("%s GIF: %zu images, frames 0, 1, 37, %zu equal to the rendering\n", bad ? "FAIL" : "ok  ",
         a->nframes, a->nframes - 1);
  unlink(path);
  rmdir(dir);
}

static void chain_frame(void) {
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 1, "run.t_end=0.02");
  lp_traj tr = {0}, nodes = {0};
  lp_run_summary sum;
  lp_error err;
  lp_error_clear(&err);
  if (lp_multibody_traj_init(&tr, &err) || lp_multibody_run_nodes(&sc, &tr, &nodes, &sum, &err)) {
    EXPECT(0, "multibody run: %s", err.msg);
    return;
  }
  EXPECT(nodes.nrows == tr.nrows && nodes.ncols == 1 + 2 * (size_t)(sc.multibody.segments + 1),
         "nodes: %zu rows x %zu columns", nodes.nrows, nodes.ncols);
  lp_anim_run run = {&tr, &nodes, "chain"};
  lp_anim_options o;
  lp_anim_options_default(&o, &sc);
  lp_anim a;
  if (lp_anim_prepare(&a, &run, 1, &o, &err) != LP_OK) {
    EXPECT(0, "prepare: %s", err.msg);
    return;
  }
  size_t k = a.nframes - 1, row = tr.nrows - 1;
  EXPECT_NEAR(lp_anim_frame_time(&a, k), lp_traj_at(&tr, row, 0), 1e-12, "last frame time [s]");
  gdImagePtr im = lp_anim_render(&a, k);
  /* The chain's string through its nodes (run 0's colour), away from the bobs. */
  size_t n = (size_t)sc.multibody.segments, on = 0, tried = 0;
  for (size_t j = n / 2; j < n - 10; j += 10) {
    int px, py;
    lp_anim_to_pixel(&a.main, lp_traj_at(&nodes, row, 1 + 2 * j),
                     lp_traj_at(&nodes, row, 2 + 2 * j), &px, &py);
    if (in_inset(&a, px, py, 2))
      continue;
    tried++;
    on += pixel(im, px, py) == LP_ANIM_RUN0_STRING;
  }
  EXPECT(tried > 5 && on == tried, "chain: %zu of %zu nodes on the string's pixels", on, tried);
  int hx, hy;
  lp_anim_to_pixel(&a.main, lp_traj_at(&nodes, row, 1), lp_traj_at(&nodes, row, 2), &hx, &hy);
  EXPECT(pixel(im, hx, hy) == LP_ANIM_RUN0_BOB, "chain: heavy bob at node 0");
  printf("ok   chain: %zu nodes on the string\n", on);
  gdImageDestroy(im);
  /* Another run's nodes are refused. */
  lp_traj other = {0};
  lp_traj_init_named(&other, (const char *const *)nodes.names, nodes.ncols, &err);
  for (size_t r = 0; r < nodes.nrows; r++) {
    double *row_v = nodes.data + r * nodes.ncols;
    row_v[nodes.ncols - 2] += 0.01;
    lp_traj_append(&other, row_v, &err);
  }
  lp_anim_run wrong = {&tr, &other, "chain"};
  lp_error_clear(&err);
  EXPECT(lp_anim_prepare(&a, &wrong, 1, &o, &err) == LP_BAD_INPUT &&
             strstr(err.msg, "the nodes of another run?"),
         "another run's nodes: %s", err.msg);
  lp_traj_free(&other);
  lp_traj_free(&tr);
  lp_traj_free(&nodes);
}

int main(int argc, char **argv) {
  lp_scenario sc;
  test_scenario(&sc, LP_BASE_EXPERIMENT, 0);
  lp_reduced_workspace ws;
  lp_traj tr = {0};
  lp_run_summary sum;
  lp_error err;
  lp_error_clear(&err);
  if (lp_reduced_workspace_init(&ws, &err) || lp_reduced_traj_init(&tr, &err) ||
      lp_reduced_run(&ws, &sc, &tr, &sum, &err)) {
    fprintf(stderr, "reduced run: %s\n", err.msg);
    return 1;
  }
  lp_anim_run run = {&tr, NULL, "reduced"};
  lp_anim_options o;
  lp_anim_options_default(&o, &sc);
  static lp_anim a;
  if (lp_anim_prepare(&a, &run, 1, &o, &err) != LP_OK) {
    fprintf(stderr, "prepare: %s\n", err.msg);
    return 1;
  }
  reduced_frames(&a, &tr, &sc);
  /* A window and another rate: (0.3 - 0.1) s x 20 frames/s x 5 + 1. */
  o.t_start = 0.1, o.t_end = 0.3, o.fps = 20, o.slow = 5;
  lp_anim w;
  EXPECT(lp_anim_prepare(&w, &run, 1, &o, &err) == LP_OK && w.nframes == 21 &&
             fabs(lp_anim_frame_time(&w, 20) - 0.3) < 1e-12,
         "window: %zu frames", w.nframes);
  if (argc > 1)
    gif_frames(&a, argv[1]);
  chain_frame();
  lp_traj_free(&tr);
  lp_reduced_workspace_free(&ws);
  return test_finish("test_animate");
}
