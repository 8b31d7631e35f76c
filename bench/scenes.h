/* utahgl benchmarks: whole scenes, written once in plain C against <GL/gl.h> and
 * <GL/osmesa.h>, built twice (bench-utahgl and bench-mesa) so both libraries run
 * exactly the same GL calls. */
#ifndef UTAHGL_BENCH_SCENES_H
#define UTAHGL_BENCH_SCENES_H

#ifdef __cplusplus
extern "C" {
#endif

int bench_scene_count(void);
const char *bench_scene_name(int i);
const char *bench_scene_description(int i);

/* Creates the scene's context and buffer, makes it current and sets up the
 * scene's state; 0 on failure. */
int bench_scene_open(int i);
/* Renders one frame of the open scene and waits for it (glFinish). */
void bench_scene_frame(int i);
/* Releases and destroys the open scene's context and buffer. */
void bench_scene_close(void);

/* GL_RENDERER and GL_VERSION of the library this binary is linked against
 * (from a temporary context); "unknown" if no context could be made. */
const char *bench_renderer(void);
const char *bench_version(void);

#ifdef __cplusplus
}
#endif

#endif /* UTAHGL_BENCH_SCENES_H */
