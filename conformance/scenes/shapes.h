/* utahgl conformance suite: small tessellation and state helpers for the scenes (no GLU). */
#ifndef UTAHGL_CONFORMANCE_SHAPES_H
#define UTAHGL_CONFORMANCE_SHAPES_H

#include <GL/gl.h>

/* Flags for the shape functions. */
enum {
  SHAPE_COLOR = 1,    /* glColor before each vertex, a smooth function of the normal */
  SHAPE_DOUBLE = 2,   /* glNormal3d / glVertex3d / glColor3d instead of the fv variants */
  SHAPE_VERTEX4 = 4,  /* glVertex4f with w = 2 (the same point, homogeneous) */
  SHAPE_NO_NORMAL = 8 /* no glNormal (unlit geometry) */
};

/* Parametric surface P(u, v), u and v in [0, 1], tessellated as nv triangle strips of nu
 * quads each. Front faces (counter-clockwise) face along dP/du x dP/dv. */
typedef void (*surface_fn)(float u, float v, float pos[3], float normal[3]);
void shape_surface(surface_fn fn, int nu, int nv, int flags);

void shape_sphere(float r, int slices, int stacks, int flags);
/* The lower half of a sphere, open at the top: its inside is made of back faces. */
void shape_bowl(float r, int slices, int stacks, int flags);
/* Torus around the z axis. */
void shape_torus(float major, float minor, int nmajor, int nminor, int flags);
/* The rectangle [x0,x1] x [y0,y1] in the plane z = 0, normal +z, nx by ny quads. */
void shape_grid(float x0, float y0, float x1, float y1, int nx, int ny, int flags);
/* A wavy sheet over [-1,1]^2: z = amp * sin(freq x) * cos(freq y), normals exact. */
void shape_wave(float amp, float freq, int n, int flags);

/* Projection and view helpers (gluPerspective / gluLookAt equivalents). */
void sc_perspective(double fovy_deg, double aspect, double znear, double zfar);
void sc_look_at(double ex, double ey, double ez, double cx, double cy, double cz, double ux,
                double uy, double uz);
/* Standard camera: perspective 40 degrees for the aspect of the buffer (or of the last
 * sc_panel), near 1, far 20; modelview
 * set to a translation of (0, 0, -dist). Leaves GL_MODELVIEW the current matrix. */
void sc_camera(double dist);
/* glViewport to panel `i` of a cols x rows grid over the buffer (row 0 at the top). */
void sc_panel(int i, int cols, int rows);

/* glLightfv / glMaterialfv with the four values given inline. */
void sc_light4(GLenum light, GLenum pname, float a, float b, float c, float d);
void sc_mat4(GLenum face, GLenum pname, float a, float b, float c, float d);
/* A plain grey-white diffuse and specular material with the given shininess, on both faces. */
void sc_material_default(float shininess);

#endif
