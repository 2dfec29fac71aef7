"""Function names of PyOpenGL 3.1.10's ``OpenGL.GL`` (GL 1.0-1.5 and its Python aliases) and
``OpenGL.GLU``, generated from PyOpenGL.  The ``OpenGL.*`` shim gives each name pyfixedgl
does not implement a stub that raises ``NullFunctionError`` naming it, so a lecture script's
star-import succeeds and the first call of a missing function says exactly what is missing.
"""

GL_FUNCTIONS = tuple("""
    glAccum glActiveTexture glAlphaFunc glAreTexturesResident glArrayElement glBegin
    glBeginQuery glBindBuffer glBindTexture glBitmap glBlendColor glBlendEquation glBlendFunc
    glBlendFuncSeparate glBufferData glBufferSubData glCallList glCallLists glClear glClearAccum
    glClearColor glClearDepth glClearIndex glClearStencil glClientActiveTexture glClipPlane
    glColor glColor3b glColor3bv glColor3d glColor3dv glColor3f glColor3fv glColor3i glColor3iv
    glColor3s glColor3sv glColor3ub glColor3ubv glColor3ui glColor3uiv glColor3us glColor3usv
    glColor4b glColor4bv glColor4d glColor4dv glColor4f glColor4fv glColor4i glColor4iv
    glColor4s glColor4sv glColor4ub glColor4ubv glColor4ui glColor4uiv glColor4us glColor4usv
    glColorMask glColorMaterial glColorPointer glColorPointerb glColorPointerd glColorPointerf
    glColorPointeri glColorPointers glColorPointerub glColorPointerui glColorPointerus
    glColorSubTable glColorTable glColorTableParameterfv glColorTableParameteriv
    glCompressedTexImage1D glCompressedTexImage2D glCompressedTexImage3D
    glCompressedTexSubImage1D glCompressedTexSubImage2D glCompressedTexSubImage3D
    glConvolutionFilter1D glConvolutionFilter2D glConvolutionParameterf glConvolutionParameterfv
    glConvolutionParameteri glConvolutionParameteriv glCopyColorSubTable glCopyColorTable
    glCopyConvolutionFilter1D glCopyConvolutionFilter2D glCopyPixels glCopyTexImage1D
    glCopyTexImage2D glCopyTexSubImage1D glCopyTexSubImage2D glCopyTexSubImage3D glCullFace
    glDeleteBuffers glDeleteLists glDeleteQueries glDeleteTextures glDepthFunc glDepthMask
    glDepthRange glDisable glDisableClientState glDrawArrays glDrawBuffer glDrawElements
    glDrawElementsub glDrawElementsui glDrawElementsus glDrawPixels glDrawPixelsb glDrawPixelsf
    glDrawPixelsi glDrawPixelss glDrawPixelsub glDrawPixelsui glDrawPixelsus glDrawRangeElements
    glEdgeFlag glEdgeFlagPointer glEdgeFlagPointerb glEdgeFlagv glEnable glEnableClientState
    glEnd glEndList glEndQuery glEvalCoord1d glEvalCoord1dv glEvalCoord1f glEvalCoord1fv
    glEvalCoord2d glEvalCoord2dv glEvalCoord2f glEvalCoord2fv glEvalMesh1 glEvalMesh2
    glEvalPoint1 glEvalPoint2 glFeedbackBuffer glFinish glFlush glFogCoordPointer glFogCoordd
    glFogCoorddv glFogCoordf glFogCoordfv glFogf glFogfv glFogi glFogiv glFrontFace glFrustum
    glGenBuffers glGenLists glGenQueries glGenTextures glGetBoolean glGetBooleanv
    glGetBufferParameteriv glGetBufferPointerv glGetBufferSubData glGetClipPlane glGetColorTable
    glGetColorTableParameterfv glGetColorTableParameteriv glGetCompressedTexImage
    glGetConvolutionFilter glGetConvolutionParameterfv glGetConvolutionParameteriv glGetDouble
    glGetDoublev glGetError glGetFloat glGetFloatv glGetHistogram glGetHistogramParameterfv
    glGetHistogramParameteriv glGetInteger glGetIntegerv glGetLightfv glGetLightiv glGetMapdv
    glGetMapfv glGetMapiv glGetMaterialfv glGetMaterialiv glGetMinmax glGetMinmaxParameterfv
    glGetMinmaxParameteriv glGetPixelMapfv glGetPixelMapuiv glGetPixelMapusv glGetPointerv
    glGetPolygonStipple glGetPolygonStippleub glGetQueryObjectiv glGetQueryObjectuiv
    glGetQueryiv glGetSeparableFilter glGetString glGetTexEnvfv glGetTexEnviv glGetTexGendv
    glGetTexGenfv glGetTexGeniv glGetTexImage glGetTexImageb glGetTexImaged glGetTexImagef
    glGetTexImagei glGetTexImages glGetTexImageub glGetTexImageui glGetTexImageus
    glGetTexLevelParameterfv glGetTexLevelParameteriv glGetTexParameterfv glGetTexParameteriv
    glHint glHistogram glIndexMask glIndexPointer glIndexPointerb glIndexPointerd
    glIndexPointerf glIndexPointeri glIndexPointers glIndexPointerub glIndexd glIndexdv glIndexf
    glIndexfv glIndexi glIndexiv glIndexs glIndexsv glIndexub glIndexubv glInitGl10VERSION
    glInitGl11VERSION glInitGl12VERSION glInitGl13VERSION glInitGl14VERSION glInitGl15VERSION
    glInitImagingARB glInitNames glInterleavedArrays glIsBuffer glIsEnabled glIsList glIsQuery
    glIsTexture glLight glLightModelf glLightModelfv glLightModeli glLightModeliv glLightf
    glLightfv glLighti glLightiv glLineStipple glLineWidth glListBase glLoadIdentity
    glLoadMatrixd glLoadMatrixf glLoadName glLoadTransposeMatrixd glLoadTransposeMatrixf
    glLogicOp glMap1d glMap1f glMap2d glMap2f glMapBuffer glMapGrid1d glMapGrid1f glMapGrid2d
    glMapGrid2f glMaterial glMaterialf glMaterialfv glMateriali glMaterialiv glMatrixMode
    glMinmax glMultMatrixd glMultMatrixf glMultTransposeMatrixd glMultTransposeMatrixf
    glMultiDrawArrays glMultiDrawElements glMultiTexCoord1d glMultiTexCoord1dv glMultiTexCoord1f
    glMultiTexCoord1fv glMultiTexCoord1i glMultiTexCoord1iv glMultiTexCoord1s glMultiTexCoord1sv
    glMultiTexCoord2d glMultiTexCoord2dv glMultiTexCoord2f glMultiTexCoord2fv glMultiTexCoord2i
    glMultiTexCoord2iv glMultiTexCoord2s glMultiTexCoord2sv glMultiTexCoord3d glMultiTexCoord3dv
    glMultiTexCoord3f glMultiTexCoord3fv glMultiTexCoord3i glMultiTexCoord3iv glMultiTexCoord3s
    glMultiTexCoord3sv glMultiTexCoord4d glMultiTexCoord4dv glMultiTexCoord4f glMultiTexCoord4fv
    glMultiTexCoord4i glMultiTexCoord4iv glMultiTexCoord4s glMultiTexCoord4sv glNewList glNormal
    glNormal3b glNormal3bv glNormal3d glNormal3dv glNormal3f glNormal3fv glNormal3i glNormal3iv
    glNormal3s glNormal3sv glNormalPointer glNormalPointerb glNormalPointerd glNormalPointerf
    glNormalPointeri glNormalPointers glOrtho glPassThrough glPixelMapfv glPixelMapuiv
    glPixelMapusv glPixelStoref glPixelStorei glPixelTransferf glPixelTransferi glPixelZoom
    glPointParameterf glPointParameterfv glPointParameteri glPointParameteriv glPointSize
    glPolygonMode glPolygonOffset glPolygonStipple glPopAttrib glPopClientAttrib glPopMatrix
    glPopName glPrioritizeTextures glPushAttrib glPushClientAttrib glPushMatrix glPushName
    glRasterPos glRasterPos2d glRasterPos2dv glRasterPos2f glRasterPos2fv glRasterPos2i
    glRasterPos2iv glRasterPos2s glRasterPos2sv glRasterPos3d glRasterPos3dv glRasterPos3f
    glRasterPos3fv glRasterPos3i glRasterPos3iv glRasterPos3s glRasterPos3sv glRasterPos4d
    glRasterPos4dv glRasterPos4f glRasterPos4fv glRasterPos4i glRasterPos4iv glRasterPos4s
    glRasterPos4sv glReadBuffer glReadPixels glReadPixelsb glReadPixelsd glReadPixelsf
    glReadPixelsi glReadPixelss glReadPixelsub glReadPixelsui glReadPixelsus glRectd glRectdv
    glRectf glRectfv glRecti glRectiv glRects glRectsv glRenderMode glResetHistogram
    glResetMinmax glRotate glRotated glRotatef glSampleCoverage glScale glScaled glScalef
    glScissor glSecondaryColor3b glSecondaryColor3bv glSecondaryColor3d glSecondaryColor3dv
    glSecondaryColor3f glSecondaryColor3fv glSecondaryColor3i glSecondaryColor3iv
    glSecondaryColor3s glSecondaryColor3sv glSecondaryColor3ub glSecondaryColor3ubv
    glSecondaryColor3ui glSecondaryColor3uiv glSecondaryColor3us glSecondaryColor3usv
    glSecondaryColorPointer glSelectBuffer glSeparableFilter2D glShadeModel glStencilFunc
    glStencilMask glStencilOp glTexCoord glTexCoord1d glTexCoord1dv glTexCoord1f glTexCoord1fv
    glTexCoord1i glTexCoord1iv glTexCoord1s glTexCoord1sv glTexCoord2d glTexCoord2dv
    glTexCoord2f glTexCoord2fv glTexCoord2i glTexCoord2iv glTexCoord2s glTexCoord2sv
    glTexCoord3d glTexCoord3dv glTexCoord3f glTexCoord3fv glTexCoord3i glTexCoord3iv
    glTexCoord3s glTexCoord3sv glTexCoord4d glTexCoord4dv glTexCoord4f glTexCoord4fv
    glTexCoord4i glTexCoord4iv glTexCoord4s glTexCoord4sv glTexCoordPointer glTexCoordPointerb
    glTexCoordPointerd glTexCoordPointerf glTexCoordPointeri glTexCoordPointers glTexEnvf
    glTexEnvfv glTexEnvi glTexEnviv glTexGend glTexGendv glTexGenf glTexGenfv glTexGeni
    glTexGeniv glTexImage1D glTexImage1Db glTexImage1Df glTexImage1Di glTexImage1Ds
    glTexImage1Dub glTexImage1Dui glTexImage1Dus glTexImage2D glTexImage2Db glTexImage2Df
    glTexImage2Di glTexImage2Ds glTexImage2Dub glTexImage2Dui glTexImage2Dus glTexImage3D
    glTexImage3Db glTexImage3Df glTexImage3Di glTexImage3Ds glTexImage3Dub glTexImage3Dui
    glTexImage3Dus glTexParameter glTexParameterf glTexParameterfv glTexParameteri
    glTexParameteriv glTexSubImage1D glTexSubImage1Db glTexSubImage1Df glTexSubImage1Di
    glTexSubImage1Ds glTexSubImage1Dub glTexSubImage1Dui glTexSubImage1Dus glTexSubImage2D
    glTexSubImage2Db glTexSubImage2Df glTexSubImage2Di glTexSubImage2Ds glTexSubImage2Dub
    glTexSubImage2Dui glTexSubImage2Dus glTexSubImage3D glTexSubImage3Db glTexSubImage3Df
    glTexSubImage3Di glTexSubImage3Ds glTexSubImage3Dub glTexSubImage3Dui glTexSubImage3Dus
    glTranslate glTranslated glTranslatef glUnmapBuffer glVertex glVertex2d glVertex2dv
    glVertex2f glVertex2fv glVertex2i glVertex2iv glVertex2s glVertex2sv glVertex3d glVertex3dv
    glVertex3f glVertex3fv glVertex3i glVertex3iv glVertex3s glVertex3sv glVertex4d glVertex4dv
    glVertex4f glVertex4fv glVertex4i glVertex4iv glVertex4s glVertex4sv glVertexPointer
    glVertexPointerb glVertexPointerd glVertexPointerf glVertexPointeri glVertexPointers
    glViewport glWindowPos2d glWindowPos2dv glWindowPos2f glWindowPos2fv glWindowPos2i
    glWindowPos2iv glWindowPos2s glWindowPos2sv glWindowPos3d glWindowPos3dv glWindowPos3f
    glWindowPos3fv glWindowPos3i glWindowPos3iv glWindowPos3s glWindowPos3sv
""".split())

GLU_FUNCTIONS = tuple("""
    gluBeginCurve gluBeginPolygon gluBeginSurface gluBeginTrim gluBuild1DMipmapLevels
    gluBuild1DMipmaps gluBuild2DMipmapLevels gluBuild2DMipmaps gluBuild3DMipmapLevels
    gluBuild3DMipmaps gluCheckExtension gluCylinder gluDeleteNurbsRenderer gluDeleteQuadric
    gluDeleteTess gluDisk gluEndCurve gluEndPolygon gluEndSurface gluEndTrim gluErrorString
    gluGetNurbsProperty gluGetString gluGetTessProperty gluLoadSamplingMatrices gluLookAt
    gluNewNurbsRenderer gluNewQuadric gluNewTess gluNextContour gluNurbsCallback
    gluNurbsCallbackData gluNurbsCallbackDataEXT gluNurbsCurve gluNurbsProperty gluNurbsSurface
    gluOrtho2D gluPartialDisk gluPerspective gluPickMatrix gluProject gluPwlCurve
    gluQuadricCallback gluQuadricDrawStyle gluQuadricNormals gluQuadricOrientation
    gluQuadricTexture gluScaleImage gluSphere gluTessBeginContour gluTessBeginPolygon
    gluTessCallback gluTessEndContour gluTessEndPolygon gluTessNormal gluTessProperty
    gluTessVertex gluUnProject gluUnProject4
""".split())
