// libGL.so.1 for captured programs: it defines nothing and needs the capturing libOSMesa.so.8,
// so that a program or library linked against libGL.so.1 (libGLU) finds every GL function there.
