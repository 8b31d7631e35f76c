// Every EGL function utahgl implements (EGL 1.5 and the client extensions'
// eglGetPlatformDisplayEXT and surface functions): return type, name,
// parameters, arguments. The drop-in libEGL.so.1 forwards each to libGL.so.1;
// eglGetProcAddress and the glvnd vendor find them by name.
UTAHGL_EGL_FUNCTION(EGLint, eglGetError, (void), ())
UTAHGL_EGL_FUNCTION(EGLDisplay, eglGetDisplay, (EGLNativeDisplayType display_id), (display_id))
UTAHGL_EGL_FUNCTION(EGLDisplay, eglGetPlatformDisplay,
                    (EGLenum platform, void* native_display, const EGLAttrib* attrib_list),
                    (platform, native_display, attrib_list))
UTAHGL_EGL_FUNCTION(EGLDisplay, eglGetPlatformDisplayEXT,
                    (EGLenum platform, void* native_display, const EGLint* attrib_list),
                    (platform, native_display, attrib_list))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglInitialize, (EGLDisplay dpy, EGLint* major, EGLint* minor),
                    (dpy, major, minor))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglTerminate, (EGLDisplay dpy), (dpy))
UTAHGL_EGL_FUNCTION(const char*, eglQueryString, (EGLDisplay dpy, EGLint name), (dpy, name))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglGetConfigs,
                    (EGLDisplay dpy, EGLConfig* configs, EGLint config_size, EGLint* num_config),
                    (dpy, configs, config_size, num_config))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglChooseConfig,
                    (EGLDisplay dpy, const EGLint* attrib_list, EGLConfig* configs,
                     EGLint config_size, EGLint* num_config),
                    (dpy, attrib_list, configs, config_size, num_config))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglGetConfigAttrib,
                    (EGLDisplay dpy, EGLConfig config, EGLint attribute, EGLint* value),
                    (dpy, config, attribute, value))
UTAHGL_EGL_FUNCTION(EGLSurface, eglCreateWindowSurface,
                    (EGLDisplay dpy, EGLConfig config, EGLNativeWindowType win,
                     const EGLint* attrib_list),
                    (dpy, config, win, attrib_list))
UTAHGL_EGL_FUNCTION(EGLSurface, eglCreatePlatformWindowSurface,
                    (EGLDisplay dpy, EGLConfig config, void* native_window,
                     const EGLAttrib* attrib_list),
                    (dpy, config, native_window, attrib_list))
UTAHGL_EGL_FUNCTION(EGLSurface, eglCreatePlatformWindowSurfaceEXT,
                    (EGLDisplay dpy, EGLConfig config, void* native_window,
                     const EGLint* attrib_list),
                    (dpy, config, native_window, attrib_list))
UTAHGL_EGL_FUNCTION(EGLSurface, eglCreatePixmapSurface,
                    (EGLDisplay dpy, EGLConfig config, EGLNativePixmapType pixmap,
                     const EGLint* attrib_list),
                    (dpy, config, pixmap, attrib_list))
UTAHGL_EGL_FUNCTION(EGLSurface, eglCreatePlatformPixmapSurface,
                    (EGLDisplay dpy, EGLConfig config, void* native_pixmap,
                     const EGLAttrib* attrib_list),
                    (dpy, config, native_pixmap, attrib_list))
UTAHGL_EGL_FUNCTION(EGLSurface, eglCreatePlatformPixmapSurfaceEXT,
                    (EGLDisplay dpy, EGLConfig config, void* native_pixmap,
                     const EGLint* attrib_list),
                    (dpy, config, native_pixmap, attrib_list))
UTAHGL_EGL_FUNCTION(EGLSurface, eglCreatePbufferSurface,
                    (EGLDisplay dpy, EGLConfig config, const EGLint* attrib_list),
                    (dpy, config, attrib_list))
UTAHGL_EGL_FUNCTION(EGLSurface, eglCreatePbufferFromClientBuffer,
                    (EGLDisplay dpy, EGLenum buftype, EGLClientBuffer buffer, EGLConfig config,
                     const EGLint* attrib_list),
                    (dpy, buftype, buffer, config, attrib_list))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglDestroySurface, (EGLDisplay dpy, EGLSurface surface),
                    (dpy, surface))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglQuerySurface,
                    (EGLDisplay dpy, EGLSurface surface, EGLint attribute, EGLint* value),
                    (dpy, surface, attribute, value))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglSurfaceAttrib,
                    (EGLDisplay dpy, EGLSurface surface, EGLint attribute, EGLint value),
                    (dpy, surface, attribute, value))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglBindTexImage,
                    (EGLDisplay dpy, EGLSurface surface, EGLint buffer), (dpy, surface, buffer))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglReleaseTexImage,
                    (EGLDisplay dpy, EGLSurface surface, EGLint buffer), (dpy, surface, buffer))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglBindAPI, (EGLenum api), (api))
UTAHGL_EGL_FUNCTION(EGLenum, eglQueryAPI, (void), ())
UTAHGL_EGL_FUNCTION(EGLContext, eglCreateContext,
                    (EGLDisplay dpy, EGLConfig config, EGLContext share_context,
                     const EGLint* attrib_list),
                    (dpy, config, share_context, attrib_list))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglDestroyContext, (EGLDisplay dpy, EGLContext ctx), (dpy, ctx))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglMakeCurrent,
                    (EGLDisplay dpy, EGLSurface draw, EGLSurface read, EGLContext ctx),
                    (dpy, draw, read, ctx))
UTAHGL_EGL_FUNCTION(EGLContext, eglGetCurrentContext, (void), ())
UTAHGL_EGL_FUNCTION(EGLSurface, eglGetCurrentSurface, (EGLint readdraw), (readdraw))
UTAHGL_EGL_FUNCTION(EGLDisplay, eglGetCurrentDisplay, (void), ())
UTAHGL_EGL_FUNCTION(EGLBoolean, eglQueryContext,
                    (EGLDisplay dpy, EGLContext ctx, EGLint attribute, EGLint* value),
                    (dpy, ctx, attribute, value))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglReleaseThread, (void), ())
UTAHGL_EGL_FUNCTION(EGLBoolean, eglWaitClient, (void), ())
UTAHGL_EGL_FUNCTION(EGLBoolean, eglWaitGL, (void), ())
UTAHGL_EGL_FUNCTION(EGLBoolean, eglWaitNative, (EGLint engine), (engine))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglSwapBuffers, (EGLDisplay dpy, EGLSurface surface),
                    (dpy, surface))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglSwapInterval, (EGLDisplay dpy, EGLint interval),
                    (dpy, interval))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglCopyBuffers,
                    (EGLDisplay dpy, EGLSurface surface, EGLNativePixmapType target),
                    (dpy, surface, target))
UTAHGL_EGL_FUNCTION(EGLSync, eglCreateSync,
                    (EGLDisplay dpy, EGLenum type, const EGLAttrib* attrib_list),
                    (dpy, type, attrib_list))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglDestroySync, (EGLDisplay dpy, EGLSync sync), (dpy, sync))
UTAHGL_EGL_FUNCTION(EGLint, eglClientWaitSync,
                    (EGLDisplay dpy, EGLSync sync, EGLint flags, EGLTime timeout),
                    (dpy, sync, flags, timeout))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglGetSyncAttrib,
                    (EGLDisplay dpy, EGLSync sync, EGLint attribute, EGLAttrib* value),
                    (dpy, sync, attribute, value))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglWaitSync, (EGLDisplay dpy, EGLSync sync, EGLint flags),
                    (dpy, sync, flags))
UTAHGL_EGL_FUNCTION(EGLImage, eglCreateImage,
                    (EGLDisplay dpy, EGLContext ctx, EGLenum target, EGLClientBuffer buffer,
                     const EGLAttrib* attrib_list),
                    (dpy, ctx, target, buffer, attrib_list))
UTAHGL_EGL_FUNCTION(EGLBoolean, eglDestroyImage, (EGLDisplay dpy, EGLImage image), (dpy, image))
UTAHGL_EGL_FUNCTION(__eglMustCastToProperFunctionPointerType, eglGetProcAddress,
                    (const char* procname), (procname))
