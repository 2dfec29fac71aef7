"""The PyOpenGL functions lecture code may call that pyfixedgl lacked: typed aliases, the
integer light/material queries, texture residency and priorities, glSampleCoverage, the
colour-index commands of an RGBA context, the ARB_imaging entry points and the glInit*
checks.  Each program runs on Mesa (PyOpenGL over OSMesa llvmpipe, one subprocess for the
file) and on pyfixedgl with the call-program machinery of test_gl_errors.py; returns,
errors and state must agree, and pixels where a call draws."""
import numpy as np
import pytest

from test_gl_errors import assert_raises_named, assert_same_drawing, assert_same_results, run_on_mesa, run_on_ours


def _np(values, dtype):
    return {"np": values, "dtype": dtype}


def _ints(*pnames):
    return [["=glGetIntegerv", p] for p in pnames]


_ARRAY_STATE = _ints("GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_TYPE", "GL_VERTEX_ARRAY_STRIDE",
                     "GL_COLOR_ARRAY_SIZE", "GL_COLOR_ARRAY_TYPE", "GL_TEXTURE_COORD_ARRAY_SIZE",
                     "GL_TEXTURE_COORD_ARRAY_TYPE", "GL_NORMAL_ARRAY_TYPE", "GL_INDEX_ARRAY_TYPE",
                     "GL_INDEX_ARRAY_STRIDE")
_IMG23 = _np([[[(4 * (3 * i + j) + k) * 9 % 256 for k in range(4)] for j in range(3)] for i in range(2)], "uint8")
_READ_TYPES = ("b", "d", "f", "i", "s", "ub", "ui", "us")
_LEVEL = [["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_WIDTH"],
          ["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_HEIGHT"], ["?err"]]
_INDEX_STATE = [["=glGetFloatv", "GL_CURRENT_INDEX"], ["=glGetIntegerv", "GL_CURRENT_INDEX"],
                ["=glGetIntegerv", "GL_INDEX_WRITEMASK"], ["=glGetFloatv", "GL_INDEX_WRITEMASK"],
                ["=glGetFloatv", "GL_INDEX_CLEAR_VALUE"], ["=glGetIntegerv", "GL_INDEX_CLEAR_VALUE"], ["?err"]]
_PRIORITY = [["=glGetTexParameterfv", "GL_TEXTURE_2D", "GL_TEXTURE_PRIORITY"], ["?err"]]
_COVERAGE = [["=glGetFloatv", "GL_SAMPLE_COVERAGE_VALUE"], ["=glGetBooleanv", "GL_SAMPLE_COVERAGE_INVERT"],
             ["=glGetIntegerv", "GL_SAMPLE_BUFFERS"], ["=glGetIntegerv", "GL_SAMPLES"], ["?err"]]

# name -> ops (each program in a fresh 4x3 context)
PROGRAMS = {
    # -- 1. typed aliases
    "pointers": [
        ["glVertexPointerd", [[0, 0], [1, 1]]], *_ARRAY_STATE, ["?err"],
        ["glVertexPointerb", [[0, 0, 1, 1]]], ["glVertexPointeri", [[0, 0, 1]]], *_ARRAY_STATE[:2],
        ["glVertexPointers", [1, 2, 3, 4]], ["glVertexPointerf", _np([[1, 2, 3]], "float64")], *_ARRAY_STATE[:2],
        ["glColorPointerub", [[0, 0, 1]]], *_ARRAY_STATE[3:5], ["glColorPointerb", [0, 0, 1, 1]], *_ARRAY_STATE[3:5],
        ["glColorPointerus", [[0, 0, 1]]], ["glColorPointerui", [[0, 0, 1, 1]]], *_ARRAY_STATE[3:5],
        ["glColorPointerd", [[0, 0, 1]]], ["glColorPointeri", [[0, 0, 1]]], ["glColorPointers", [[0, 0, 1]]],
        *_ARRAY_STATE[3:5], ["glColorPointerf", [[0, 0, 1, 1]]], *_ARRAY_STATE[3:5],
        ["glTexCoordPointerb", [[0, 0, 1]]], *_ARRAY_STATE[5:7], ["glTexCoordPointerd", [[0.5]]],
        *_ARRAY_STATE[5:7], ["glTexCoordPointers", [[0, 0, 1, 1]]], ["glTexCoordPointeri", [[1, 2]]],
        ["glTexCoordPointerf", [[1, 2, 3]]], *_ARRAY_STATE[5:7],
        ["glTexCoordPointers", [[0, 0, 1, 1, 1]]], ["?err"], *_ARRAY_STATE[5:6],
        ["glNormalPointeri", [[0, 0, 1]]], *_ARRAY_STATE[7:8], ["glNormalPointerb", [[0, 0, 1]]],
        *_ARRAY_STATE[7:8], ["glNormalPointerd", [[0, 0, 1]]], ["glNormalPointers", [[0, 0, 1]]],
        *_ARRAY_STATE[7:8], ["glNormalPointerf", [[0, 0, 1]]], *_ARRAY_STATE[7:8], ["?err"]],
    "typed_images_2d": [
        ["glBindTexture", "GL_TEXTURE_2D", 1],
        ["glTexImage2Dub", "GL_TEXTURE_2D", 0, "GL_RGBA", 0, "GL_RGBA", _IMG23], *_LEVEL,
        *[["=glGetTexImage" + s, "GL_TEXTURE_2D", 0, "GL_RGBA"] for s in _READ_TYPES], ["?err"],
        ["=glGetTexImagef", "GL_TEXTURE_2D", 0, "GL_LUMINANCE"], ["=glGetTexImageus", "GL_TEXTURE_2D", 0, "GL_RGB"],
        ["=glGetTexImageub", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_FLOAT"],
        ["=glGetTexImageub", "GL_TEXTURE_2D", 0, "GL_RGB", "GL_UNSIGNED_BYTE", None, None],
        ["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_LUMINANCE", "GL_UNSIGNED_BYTE", None, None],
        ["glTexSubImage2Dub", "GL_TEXTURE_2D", 0, 0, 1, "GL_RGBA", _np([[[9, 8, 7, 6]]], "uint8")],
        ["glTexSubImage2Dus", "GL_TEXTURE_2D", 0, 1, 0, "GL_RGB", _np([[[65535, 0, 32768]]], "uint16")],
        ["glTexSubImage2Df", "GL_TEXTURE_2D", 0, 1, 2, "GL_RGBA", [[[0.25, 0.5, 0.75, 1.0]]]],
        ["=glGetTexImageub", "GL_TEXTURE_2D", 0, "GL_RGBA"], ["?err"],
        ["glTexImage2Df", "GL_TEXTURE_2D", 0, "GL_RGBA", 0, "GL_RGBA", [[[0.5, 0.25, 1, 1]]]], *_LEVEL,
        ["glTexImage2Ds", "GL_TEXTURE_2D", 0, "GL_RGB", 0, "GL_RGB", _np([[[32767, 0, 16384]] * 2] * 4, "int16")],
        *_LEVEL, ["=glGetTexImageub", "GL_TEXTURE_2D", 0, "GL_RGBA"],
        ["glTexImage2Di", "GL_TEXTURE_2D", 0, "GL_RGBA", 0, "GL_RGBA", [[[2147483647, 0, 1073741824, -5]]]],
        ["glTexImage2Dui", "GL_TEXTURE_2D", 0, "GL_RGBA", 0, "GL_RGBA", [[[4294967295, 0, 2147483648, 7]]]],
        ["=glGetTexImageub", "GL_TEXTURE_2D", 0, "GL_RGBA"],
        ["glTexImage2Db", "GL_TEXTURE_2D", 0, "GL_RGBA", 0, "GL_RGBA", [[[127, 0, 64, -3]]]],
        ["=glGetTexImageub", "GL_TEXTURE_2D", 0, "GL_RGBA"], ["?err"]],
    "typed_images_1d": [
        ["glTexImage1Dus", "GL_TEXTURE_1D", 0, "GL_RGBA", 0, "GL_RGBA", _np([[65535, 0, 257, 514]] * 3, "uint16")],
        ["=glGetTexLevelParameteriv", "GL_TEXTURE_1D", 0, "GL_TEXTURE_WIDTH"],
        ["=glGetTexImageub", "GL_TEXTURE_1D", 0, "GL_RGBA"],
        ["glTexSubImage1Di", "GL_TEXTURE_1D", 0, 1, "GL_RGBA", [[2147483647, 0, 0, 2147483647]]],
        ["glTexSubImage1Db", "GL_TEXTURE_1D", 0, 2, "GL_RGB", [[127, 127, 0]]],
        ["=glGetTexImageub", "GL_TEXTURE_1D", 0, "GL_RGBA"],
        ["glTexImage1Df", "GL_TEXTURE_1D", 0, "GL_RGB", 0, "GL_RGB", [[0.5, 0.25, 1.0], [1, 1, 0]]],
        ["glTexImage1Ds", "GL_TEXTURE_1D", 0, "GL_RGB", 0, "GL_RGB", [[100, 200, 300]]],
        ["glTexImage1Dui", "GL_TEXTURE_1D", 0, "GL_RGB", 0, "GL_RGB", [[1, 2, 3]]],
        ["glTexImage1Db", "GL_TEXTURE_1D", 0, "GL_RGB", 0, "GL_RGB", [[1, 2, 3], [4, 5, 6]]],
        ["glTexImage1Dub", "GL_TEXTURE_1D", 0, "GL_RGB", 0, "GL_RGB", [[10, 20, 30]]],
        ["glTexImage1Di", "GL_TEXTURE_1D", 0, "GL_RGB", 0, "GL_RGB", [[1, 2, 3]]],
        ["glTexSubImage1Dus", "GL_TEXTURE_1D", 0, 0, "GL_RGB", [[65535, 0, 0]]],
        ["glTexSubImage1Ds", "GL_TEXTURE_1D", 0, 0, "GL_RGB", [[0, 32767, 0]]],
        ["glTexSubImage1Dub", "GL_TEXTURE_1D", 0, 0, "GL_RGB", [[7, 7, 7]]],
        ["glTexSubImage1Dui", "GL_TEXTURE_1D", 0, 0, "GL_RGB", [[7, 7, 7]]],
        ["glTexSubImage1Df", "GL_TEXTURE_1D", 0, 0, "GL_RGB", [[0.5, 0.5, 0.5]]],
        ["=glGetTexLevelParameteriv", "GL_TEXTURE_1D", 0, "GL_TEXTURE_WIDTH"],
        ["=glGetTexImageub", "GL_TEXTURE_1D", 0, "GL_RGB"], ["?err"]],
    "typed_read_pixels": [
        ["glClearColor", 0.2, 0.4, 0.6, 0.8], ["glClear", "GL_COLOR_BUFFER_BIT"],
        ["glDrawPixelsub", "GL_RGBA", _IMG23],
        *[["=glReadPixels" + s, 0, 0, 4, 3, "GL_RGBA"] for s in _READ_TYPES], ["?err"],
        ["=glReadPixelsf", 0, 0, 4, 3, "GL_RGB"], ["=glReadPixelsus", 0, 0, 3, 2, "GL_RED"],
        ["=glReadPixelsi", 1, 1, 2, 2, "GL_GREEN"], ["=glReadPixelsf", 0, 0, 2, 1, "GL_RGBA", "GL_UNSIGNED_BYTE"],
        # outputType other than bytes: the array (PyOpenGL's images.py)
        ["=glReadPixelsub", 0, 0, 4, 3, "GL_RGBA", "GL_UNSIGNED_BYTE", None, None],
        ["=glReadPixelsub", 0, 0, 4, 3, "GL_RED", "GL_UNSIGNED_BYTE", None, None],
        ["=glReadPixels", 0, 0, 3, 2, "GL_RGB", "GL_UNSIGNED_BYTE", None, None],
        ["?err"]],
    # -- 2. queries
    "light_material_iv": [
        ["glLightf", "GL_LIGHT0", "GL_SPOT_CUTOFF", 30.6], ["glLightf", "GL_LIGHT0", "GL_SPOT_EXPONENT", 2.5],
        ["glLightfv", "GL_LIGHT0", "GL_DIFFUSE", [0.5, 0.25, -0.3, 1.0]],
        ["glLightfv", "GL_LIGHT0", "GL_SPECULAR", [1.5, -1.5, 0.1, 0.999]],
        ["glLightfv", "GL_LIGHT0", "GL_POSITION", [1.5, 2.5, -3.5, 0.0]],
        ["glLightfv", "GL_LIGHT0", "GL_SPOT_DIRECTION", [0.7, -0.2, -2.9]],
        ["glLightf", "GL_LIGHT0", "GL_LINEAR_ATTENUATION", 0.75],
        *[["=glGetLightiv", "GL_LIGHT0", p] for p in (
            "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION", "GL_SPOT_CUTOFF",
            "GL_SPOT_EXPONENT", "GL_CONSTANT_ATTENUATION", "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION")],
        ["=glGetLightiv", "GL_LIGHT1", "GL_DIFFUSE"], ["?err"],
        ["glGetLightiv", "GL_LIGHT0+8", "GL_DIFFUSE"], ["?err"],
        ["glMaterialfv", "GL_FRONT", "GL_DIFFUSE", [0.5, 0.25, -0.3, 1.0]],
        ["glMaterialfv", "GL_BACK", "GL_EMISSION", [0.1, 0.9, 0.3, 0.4]],
        ["glMaterialf", "GL_FRONT", "GL_SHININESS", 20.7], ["glMaterialf", "GL_BACK", "GL_SHININESS", 20.5],
        *[["=glGetMaterialiv", f, p] for f in ("GL_FRONT", "GL_BACK") for p in (
            "GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS")], ["?err"],
        ["glGetMaterialiv", "GL_FRONT_AND_BACK", "GL_DIFFUSE"], ["?err"]],
    "tex_level_parameter_fv": [
        ["glBindTexture", "GL_TEXTURE_2D", 3],
        ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 2, 4, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", _np([7] * 32, "uint8")],
        *[["=glGetTexLevelParameterfv", "GL_TEXTURE_2D", 0, p] for p in (
            "GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_BORDER")],
        ["=glGetTexLevelParameterfv", "GL_TEXTURE_2D", 1, "GL_TEXTURE_WIDTH"], ["?err"],
        ["glGetTexLevelParameterfv", 0x1234, 0, "GL_TEXTURE_WIDTH"], ["?err"],
        ["glGetTexLevelParameterfv", "GL_TEXTURE_2D", -1, "GL_TEXTURE_WIDTH"], ["?err"]],
    "residency_and_priority": [
        ["glBindTexture", "GL_TEXTURE_2D", 3], ["glBindTexture", "GL_TEXTURE_2D", 1],
        ["glBindTexture", "GL_TEXTURE_2D", 3],
        ["=glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_RESIDENT"], *_PRIORITY,
        ["=glAreTexturesResident", [3]], ["?err"], ["=glAreTexturesResident", [3, 1]], ["?err"],
        ["=glAreTexturesResident", {"np": [3], "dtype": "uint32"}], ["=glAreTexturesResident", []], ["?err"],
        ["=glAreTexturesResident", [3, 0]], ["?err"], ["=glAreTexturesResident", [99]], ["?err"],
        ["=glAreTexturesResident", 1, [3]], ["?err"], ["=glAreTexturesResident", [3, 1, 3]],
        ["=glAreTexturesResident", [3], _np([5], "uint8")], ["=glAreTexturesResident", [0], _np([5], "uint8")],
        ["=glAreTexturesResident", [3, 1], _np([0, 0], "uint8")], ["?err"],
        ["glPrioritizeTextures", 1, [3], [0.25]], *_PRIORITY,
        ["glPrioritizeTextures", 2, [3, 9], [1.5, 0.5]], *_PRIORITY, ["=glIsTexture", 9],
        ["glPrioritizeTextures", 2, [0, 3], [0.5, -0.5]], *_PRIORITY,
        ["glPrioritizeTextures", 1, _np([3], "uint32"), _np([0.75], "float32")], *_PRIORITY,
        ["glPrioritizeTextures", 1, [3, 3], [0.5, 0.1]], *_PRIORITY,
        ["glPrioritizeTextures", -1, [3], [0.5]], *_PRIORITY,
        ["glBegin", "GL_POINTS"], ["glPrioritizeTextures", 1, [3], [0.5]], ["glEnd"], *_PRIORITY,
        # compiled into a display list (dlist.c save_PrioritizeTextures): done at glCallList
        ["glNewList", 1, "GL_COMPILE"], ["glPrioritizeTextures", 1, [3], [0.125]], ["glEndList"], *_PRIORITY,
        ["glCallList", 1], *_PRIORITY,
        # PyOpenGL's glTexParameter: glTexParameterf for a float, i for an int, fv for a sequence
        ["glTexParameter", "GL_TEXTURE_2D", "GL_TEXTURE_PRIORITY", 0.375], *_PRIORITY,
        ["glTexParameter", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"],
        ["glTexParameter", "GL_TEXTURE_2D", "GL_TEXTURE_BORDER_COLOR", [0.25, 0.5, 0.75, 1.0]],
        ["=glGetTexParameteriv", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER"],
        ["=glGetTexParameterfv", "GL_TEXTURE_2D", "GL_TEXTURE_BORDER_COLOR"], ["?err"]],
    "sample_coverage": [
        *_COVERAGE, ["glSampleCoverage", 0.3, "GL_TRUE"], *_COVERAGE,
        ["=glGetFloatv", "GL_SAMPLE_COVERAGE_INVERT"],
        ["glSampleCoverage", 1.5, "GL_FALSE"], *_COVERAGE, ["glSampleCoverage", -1.5, "GL_TRUE"], *_COVERAGE,
        ["glEnable", "GL_SAMPLE_COVERAGE"], ["=glIsEnabled", "GL_SAMPLE_COVERAGE"],
        ["glPushAttrib", "GL_MULTISAMPLE_BIT"], ["glSampleCoverage", 0.5, "GL_FALSE"],
        ["glDisable", "GL_SAMPLE_COVERAGE"], *_COVERAGE, ["glPopAttrib"], *_COVERAGE,
        ["=glIsEnabled", "GL_SAMPLE_COVERAGE"],
        ["glBegin", "GL_POINTS"], ["glSampleCoverage", 0.5, "GL_FALSE"], ["glEnd"], *_COVERAGE,
        ["glNewList", 1, "GL_COMPILE"], ["glSampleCoverage", 0.25, "GL_TRUE"], ["glEndList"], *_COVERAGE,
        ["glCallList", 1], *_COVERAGE],
    "version_checks": [["=glInitGl%dVERSION" % (10 + m)] for m in range(6)] + [["=glInitImagingARB"], ["?err"]],
    # -- 3. colour index in an RGBA context
    "index_state": [
        *_INDEX_STATE,
        ["glIndexf", 3.7], *_INDEX_STATE[:2], ["glIndexi", -5], *_INDEX_STATE[:1], ["glIndexub", 200],
        *_INDEX_STATE[:1], ["glIndexs", -7], *_INDEX_STATE[:1], ["glIndexd", 2.5], *_INDEX_STATE[:2],
        ["glIndexfv", [1.25]], *_INDEX_STATE[:1], ["glIndexdv", [4.5]], *_INDEX_STATE[:2],
        ["glIndexiv", [6]], *_INDEX_STATE[:1], ["glIndexsv", [8]], *_INDEX_STATE[:1],
        ["glIndexubv", [9]], *_INDEX_STATE[:1], ["glIndexf", -2.5], *_INDEX_STATE[:2],
        ["glBegin", "GL_POINTS"], ["glIndexi", 3], ["glEnd"], *_INDEX_STATE[:2],
        ["glIndexMask", 5], *_INDEX_STATE[2:4], ["glIndexMask", 0xFFFFFFFF], *_INDEX_STATE[2:4],
        ["glIndexMask", 0x80000001], *_INDEX_STATE[2:4],
        ["glClearIndex", 3.6], *_INDEX_STATE[4:], ["glClearIndex", -2.5], *_INDEX_STATE[4:],
        *_ints("GL_INDEX_BITS", "GL_INDEX_MODE", "GL_RGBA_MODE", "GL_CURRENT_RASTER_INDEX"), ["?err"],
        # capabilities are glGet names: the index ones and others
        *[x for cap in ("GL_INDEX_LOGIC_OP", "GL_MAP1_INDEX", "GL_MAP2_INDEX", "GL_DITHER", "GL_TEXTURE_2D",
                        "GL_POLYGON_OFFSET_FILL", "GL_SAMPLE_ALPHA_TO_ONE")
          for x in (["=glGetIntegerv", cap], ["glEnable", cap], ["=glGetBooleanv", cap], ["=glGetFloatv", cap],
                    ["glDisable", cap], ["=glGetIntegerv", cap])], ["?err"],
        # attribute groups: GL_CURRENT_BIT (the index), GL_COLOR_BUFFER_BIT (mask, clear index)
        ["glIndexf", 4.0], ["glIndexMask", 3], ["glClearIndex", 2.0],
        ["glPushAttrib", "GL_CURRENT_BIT"], ["glPushAttrib", "GL_COLOR_BUFFER_BIT"],
        ["glIndexf", 9.0], ["glIndexMask", 12], ["glClearIndex", 7.0], *_INDEX_STATE,
        ["glPopAttrib"], *_INDEX_STATE, ["glPopAttrib"], *_INDEX_STATE,
        ["glBegin", "GL_POINTS"], ["glIndexMask", 1], ["glClearIndex", 1.0], ["glEnd"], *_INDEX_STATE,
        # compiled into display lists (dlist.c), done at glCallList.  (Not glClearIndex: a
        # listed glClearIndex(4.0) replays on libosmesa6 as the clear index 1082130432, the
        # float's bits read as an integer; pyfixedgl replays 4.0.)
        ["glNewList", 1, "GL_COMPILE"], ["glIndexf", 6.0], ["glIndexMask", 9],
        ["glIndexsv", [11]], ["glEndList"], *_INDEX_STATE, ["glCallList", 1], *_INDEX_STATE],
    "index_pointer": [
        ["=glIsEnabled", "GL_INDEX_ARRAY"], ["=glGetIntegerv", "GL_INDEX_ARRAY"], *_ARRAY_STATE[8:],
        ["glEnableClientState", "GL_INDEX_ARRAY"], ["=glIsEnabled", "GL_INDEX_ARRAY"],
        ["glIndexPointer", "GL_FLOAT", 0, [1.0, 2.0]], *_ARRAY_STATE[8:],
        ["glIndexPointer", "GL_BYTE", 0, [1, 2]], ["?err"], *_ARRAY_STATE[8:],
        ["glIndexPointer", "GL_UNSIGNED_BYTE", 4, [1, 2]], *_ARRAY_STATE[8:],
        ["glIndexPointer", "GL_UNSIGNED_SHORT", 0, [1, 2]], ["?err"],
        # (a negative stride: GL_INVALID_VALUE, after which libosmesa6 reads the new type and
        # stride back all the same, where pyfixedgl keeps the array as it was, as
        # test_edge_flags.py notes: only the error is compared)
        ["glIndexPointer", "GL_SHORT", -1, [1, 2]], ["?err"], ["glIndexPointer", "GL_FLOAT", 0, [1.0]],
        ["glIndexPointer", "GL_DOUBLE", 16, [1.0, 2.0]], *_ARRAY_STATE[8:],
        *[x for s in ("d", "b", "ub", "s", "i", "f") for x in ([["glIndexPointer" + s, [[1], [2]]]] + _ARRAY_STATE[8:9])],
        ["glPushClientAttrib", "GL_CLIENT_VERTEX_ARRAY_BIT"], ["glIndexPointers", [1]],
        ["glDisableClientState", "GL_INDEX_ARRAY"], *_ARRAY_STATE[8:9], ["glPopClientAttrib"],
        *_ARRAY_STATE[8:9], ["=glIsEnabled", "GL_INDEX_ARRAY"], ["?err"]],
    # -- 4. ARB_imaging: not exported by Mesa 22.3 (PyOpenGL raises NullFunctionError)
    "imaging": [
        ["glColorTable", "GL_COLOR_TABLE", "GL_RGBA", 4, "GL_RGBA", "GL_UNSIGNED_BYTE", _np([0] * 16, "uint8")],
        ["glColorSubTable", "GL_COLOR_TABLE", 0, 2, "GL_RGBA", "GL_UNSIGNED_BYTE", _np([0] * 16, "uint8")],
        ["glColorTableParameterfv", "GL_COLOR_TABLE", "GL_COLOR_TABLE_SCALE", [1, 1, 1, 1]],
        ["glColorTableParameteriv", "GL_COLOR_TABLE", "GL_COLOR_TABLE_SCALE", [1, 1, 1, 1]],
        ["glCopyColorTable", "GL_COLOR_TABLE", "GL_RGBA", 0, 0, 4], ["glCopyColorSubTable", "GL_COLOR_TABLE", 0, 0, 0, 4],
        ["glGetColorTable", "GL_COLOR_TABLE", "GL_RGBA", "GL_UNSIGNED_BYTE"],
        ["glGetColorTableParameterfv", "GL_COLOR_TABLE", "GL_COLOR_TABLE_SCALE"],
        ["glGetColorTableParameteriv", "GL_COLOR_TABLE", "GL_COLOR_TABLE_WIDTH"],
        ["glConvolutionFilter1D", "GL_CONVOLUTION_1D", "GL_RGBA", 4, "GL_RGBA", "GL_UNSIGNED_BYTE", _np([0] * 16, "uint8")],
        ["glConvolutionFilter2D", "GL_CONVOLUTION_2D", "GL_RGBA", 2, 2, "GL_RGBA", "GL_UNSIGNED_BYTE",
         _np([0] * 16, "uint8")],
        ["glConvolutionParameterf", "GL_CONVOLUTION_2D", "GL_CONVOLUTION_BORDER_MODE", "GL_REDUCE"],
        ["glConvolutionParameterfv", "GL_CONVOLUTION_2D", "GL_CONVOLUTION_FILTER_SCALE", [1, 1, 1, 1]],
        ["glConvolutionParameteri", "GL_CONVOLUTION_2D", "GL_CONVOLUTION_BORDER_MODE", "GL_REDUCE"],
        ["glConvolutionParameteriv", "GL_CONVOLUTION_2D", "GL_CONVOLUTION_FILTER_SCALE", [1, 1, 1, 1]],
        ["glCopyConvolutionFilter1D", "GL_CONVOLUTION_1D", "GL_RGBA", 0, 0, 4],
        ["glCopyConvolutionFilter2D", "GL_CONVOLUTION_2D", "GL_RGBA", 0, 0, 2, 2],
        ["glGetConvolutionFilter", "GL_CONVOLUTION_1D", "GL_RGBA", "GL_UNSIGNED_BYTE"],
        ["glGetConvolutionParameterfv", "GL_CONVOLUTION_2D", "GL_CONVOLUTION_BORDER_MODE"],
        ["glGetConvolutionParameteriv", "GL_CONVOLUTION_2D", "GL_CONVOLUTION_WIDTH"],
        ["glSeparableFilter2D", "GL_SEPARABLE_2D", "GL_RGBA", 2, 2, "GL_RGBA", "GL_UNSIGNED_BYTE",
         _np([0] * 16, "uint8"), _np([0] * 16, "uint8")],
        ["glGetSeparableFilter", "GL_SEPARABLE_2D", "GL_RGBA", "GL_UNSIGNED_BYTE"],
        ["glHistogram", "GL_HISTOGRAM", 16, "GL_RGBA", "GL_FALSE"],
        ["glGetHistogram", "GL_HISTOGRAM", "GL_FALSE", "GL_RGBA", "GL_UNSIGNED_BYTE"],
        ["glGetHistogramParameterfv", "GL_HISTOGRAM", "GL_HISTOGRAM_WIDTH"],
        ["glGetHistogramParameteriv", "GL_HISTOGRAM", "GL_HISTOGRAM_WIDTH"], ["glResetHistogram", "GL_HISTOGRAM"],
        ["glMinmax", "GL_MINMAX", "GL_RGBA", "GL_FALSE"],
        ["glGetMinmax", "GL_MINMAX", "GL_FALSE", "GL_RGBA", "GL_UNSIGNED_BYTE"],
        ["glGetMinmaxParameterfv", "GL_MINMAX", "GL_MINMAX_FORMAT"],
        ["glGetMinmaxParameteriv", "GL_MINMAX", "GL_MINMAX_FORMAT"], ["glResetMinmax", "GL_MINMAX"], ["?err"],
        *[x for cap in ("GL_COLOR_TABLE", "GL_POST_CONVOLUTION_COLOR_TABLE", "GL_POST_COLOR_MATRIX_COLOR_TABLE",
                        "GL_CONVOLUTION_1D", "GL_CONVOLUTION_2D", "GL_SEPARABLE_2D", "GL_HISTOGRAM", "GL_MINMAX")
          for x in (["glEnable", cap], ["?err"], ["=glIsEnabled", cap], ["?err"])]],
}

# -- 5. compressed textures (S3TC): random blocks, both DXT1 modes and both DXT5 alpha modes
_RNG = np.random.RandomState(7)
_DXT1, _DXT1A, _DXT3, _DXT5 = 0x83F0, 0x83F1, 0x83F2, 0x83F3
_BLOCK = {_DXT1: 8, _DXT1A: 8, _DXT3: 16, _DXT5: 16}


def _blocks(fmt, w, h):
    n = ((w + 3) // 4) * ((h + 3) // 4)
    return _np(_RNG.randint(0, 256, n * _BLOCK[fmt]).tolist(), "uint8")


_CLEVEL = [["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, p] for p in (
    "GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT", "GL_TEXTURE_COMPRESSED",
    "GL_TEXTURE_COMPRESSED_IMAGE_SIZE")] + [["=glGetTexImage", "GL_TEXTURE_2D", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"],
                                            ["?err"]]
for _fmt in _BLOCK:
    for _w, _h in ((8, 8), (6, 5), (1, 2)):
        PROGRAMS[f"compressed_{_fmt:x}_{_w}x{_h}"] = [
            ["glBindTexture", "GL_TEXTURE_2D", 1],
            ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, _fmt, _w, _h, 0, _blocks(_fmt, _w, _h)], *_CLEVEL,
            ["glGetCompressedTexImage", "GL_TEXTURE_2D", 0, {"ct": "GLubyte", "v": [0] * 64}], ["?ct"], ["?err"]]
PROGRAMS["compressed_sub_image"] = [
    ["glBindTexture", "GL_TEXTURE_2D", 1],
    ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, _DXT5, 8, 6, 0, _blocks(_DXT5, 8, 6)],
    ["glCompressedTexSubImage2D", "GL_TEXTURE_2D", 0, 4, 0, 4, 4, _DXT5, _blocks(_DXT5, 4, 4)], *_CLEVEL,
    ["glCompressedTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 4, 8, 2, _DXT5, _blocks(_DXT5, 8, 2)], *_CLEVEL,
    ["glGetCompressedTexImage", "GL_TEXTURE_2D", 0, {"ct": "GLubyte", "v": [0] * 96}], ["?ct"],
    ["glCompressedTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 4, 4, _DXT1, _blocks(_DXT1, 4, 4)], ["?err"],
    ["glCompressedTexSubImage2D", "GL_TEXTURE_2D", 0, 4, 0, 8, 4, _DXT5, _blocks(_DXT5, 8, 4)], ["?err"],
    ["glCompressedTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 4, 4, _DXT5, _blocks(_DXT5, 4, 8)], ["?err"],
    ["glCompressedTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 4, 4, "GL_RGBA", _blocks(_DXT5, 4, 4)], ["?err"],
    ["glCompressedTexSubImage2D", "GL_TEXTURE_2D", 1, 0, 0, 4, 4, _DXT5, _blocks(_DXT5, 4, 4)], ["?err"],
    ["glCompressedTexSubImage1D", "GL_TEXTURE_1D", 0, 0, 4, _DXT1, _blocks(_DXT1, 4, 1)], ["?err"], *_CLEVEL]
PROGRAMS["compressed_proxy_and_cube_face"] = [
    ["glCompressedTexImage2D", "GL_PROXY_TEXTURE_2D", 0, _DXT3, 8, 4, 0, _blocks(_DXT3, 8, 4)], ["?err"],
    *[["=glGetTexLevelParameteriv", "GL_PROXY_TEXTURE_2D", 0, p] for p in (
        "GL_TEXTURE_WIDTH", "GL_TEXTURE_HEIGHT", "GL_TEXTURE_INTERNAL_FORMAT")], ["?err"],
    ["glBindTexture", "GL_TEXTURE_CUBE_MAP", 2],
    ["glCompressedTexImage2D", "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z", 0, _DXT1, 4, 4, 0, _blocks(_DXT1, 4, 4)],
    ["glCompressedTexImage2D", "GL_TEXTURE_CUBE_MAP_POSITIVE_X", 0, _DXT1, 8, 4, 0, _blocks(_DXT1, 8, 4)], ["?err"],
    ["=glGetTexImage", "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z", 0, "GL_RGBA", "GL_UNSIGNED_BYTE"],
    ["=glGetTexLevelParameteriv", "GL_TEXTURE_CUBE_MAP_NEGATIVE_Z", 0, "GL_TEXTURE_COMPRESSED"], ["?err"],
    # compiled into a display list (dlist.c save_CompressedTexImage2D), done at glCallList
    ["glBindTexture", "GL_TEXTURE_2D", 3], ["glNewList", 1, "GL_COMPILE"],
    ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, _DXT5, 4, 8, 0, _blocks(_DXT5, 4, 8)], ["glEndList"],
    ["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_WIDTH"], ["glCallList", 1], *_CLEVEL]
PROGRAMS["compressed_errors"] = [
    ["glBindTexture", "GL_TEXTURE_2D", 1],
    *[x for call in (
        ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, _DXT1, 4, 4, 0, _np([1] * 7, "uint8")],
        ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, _DXT1, 4, 4, 0, _np([1] * 16, "uint8")],
        ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 4, 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, "GL_COMPRESSED_RGBA", 4, 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, 0x1234, 4, 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, _DXT1, 4, 4, 1, _np([1] * 8, "uint8")],
        ["glCompressedTexImage2D", "GL_TEXTURE_2D", -1, _DXT1, 4, 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, _DXT1, -4, 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage2D", 0x1234, 0, _DXT1, 4, 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage2D", "GL_TEXTURE_1D", 0, _DXT1, 4, 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, _DXT1, 8, 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage2D", "GL_PROXY_TEXTURE_2D", 0, _DXT1, 4, 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage1D", "GL_TEXTURE_1D", 0, _DXT1, 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage1D", "GL_TEXTURE_1D", 0, "GL_RGBA", 4, 0, _np([1] * 8, "uint8")],
        ["glCompressedTexImage1D", 0x1234, 0, _DXT1, 4, 0, _np([1] * 8, "uint8")],
        ["glGetCompressedTexImage", "GL_TEXTURE_2D", 0, {"ct": "GLubyte", "v": [0] * 8}],
        ["glGetCompressedTexImage", "GL_TEXTURE_2D", 3, {"ct": "GLubyte", "v": [0] * 8}]) for x in (call, ["?err"])],
    ["glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGBA", 2, 2, 0, "GL_RGBA", "GL_UNSIGNED_BYTE", _np([9] * 16, "uint8")],
    ["glGetCompressedTexImage", "GL_TEXTURE_2D", 0, {"ct": "GLubyte", "v": [0] * 8}], ["?err"],
    ["=glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_COMPRESSED"],
    ["glGetTexLevelParameteriv", "GL_TEXTURE_2D", 0, "GL_TEXTURE_COMPRESSED_IMAGE_SIZE"], ["?err"],
    ["glCompressedTexSubImage2D", "GL_TEXTURE_2D", 0, 0, 0, 4, 4, _DXT1, _np([1] * 8, "uint8")], ["?err"],
    ["glBegin", "GL_POINTS"], ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, _DXT1, 4, 4, 0, _np([1] * 8, "uint8")],
    ["glEnd"], ["?err"], *_CLEVEL]

# drawn: name -> ops after a black clear of a 6x4 window with an orthographic projection
_DRAW_SIZE = (6, 4)
_DRAW_PREFIX = [["glMatrixMode", "GL_PROJECTION"], ["glLoadIdentity"], ["glOrtho", 0, 6, 0, 4, -1, 1],
                ["glMatrixMode", "GL_MODELVIEW"], ["glClearColor", 0, 0, 0, 0], ["glClear", "GL_COLOR_BUFFER_BIT"]]
_POINTS = [[0.5, 0.5], [1.5, 2.5], [3.5, 1.5], [5.5, 3.5]]
# (rows of whole 4-byte groups: GL_UNPACK_ALIGNMENT stays 4, and a padded last row would
# make Mesa read past the array)
DRAWINGS = {
    "draw_elements_typed": [
        ["glEnableClientState", "GL_VERTEX_ARRAY"], ["glEnableClientState", "GL_COLOR_ARRAY"],
        ["glVertexPointerf", _POINTS],
        ["glColorPointerub", [[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 0]]],
        ["glDrawElementsub", "GL_POINTS", [0, 2]], ["glColorPointerf", [[1, 1, 1], [0.5, 0.5, 0.5], [0, 1, 1], [1, 0, 1]]],
        ["glDrawElementsus", "GL_POINTS", [[1]]], ["glVertexPointeri", [[0, 0], [6, 0], [6, 4]]],
        ["glColorPointerb", [[127, 0, 64]] * 3], ["glDrawElementsui", "GL_LINE_STRIP", _np([0, 1, 2], "int64")]],
    "draw_pixels_typed": [
        ["glRasterPos2i", 0, 0], ["glDrawPixelsub", "GL_RGBA", _np([[[200, 10, 20, 255]] * 3] * 2, "uint8")],
        ["glRasterPos2i", 2, 0], ["glDrawPixelsus", "GL_RGB", _np([[[65535, 0, 32768]], [[0, 65535, 0]]], "uint16")],
        ["glRasterPos2i", 3, 0], ["glDrawPixelsb", "GL_RGBA", [[[127, 0, 64, 127]]]],
        ["glRasterPos2i", 3, 1], ["glDrawPixelsui", "GL_RGBA", [[[4294967295, 0, 2147483648, 4294967295]]]],
        ["glRasterPos2i", 4, 0], ["glDrawPixelsi", "GL_RGBA", [[[2147483647, 1073741824, 0, 2147483647]]] * 2],
        ["glRasterPos2i", 5, 0], ["glDrawPixelss", "GL_RGBA", [[[32767, 0, 16384, 32767]] * 4]],
        ["glRasterPos2i", 0, 3], ["glDrawPixelsf", "GL_RGB", [[[0.25, 0.5, 0.75]]] * 2]],
    # the index array and index commands draw nothing different in RGBA (Mesa ignores them)
    "index_array_enabled": [
        ["glEnableClientState", "GL_VERTEX_ARRAY"], ["glEnableClientState", "GL_INDEX_ARRAY"],
        ["glVertexPointerf", _POINTS], ["glIndexPointerf", [[3.0], [7.0], [1.0], [2.0]]], ["glIndexf", 5.0],
        ["glIndexMask", 0], ["glColor3f", 0.25, 0.75, 0.5], ["glDrawArrays", "GL_POINTS", 0, 4],
        ["glBegin", "GL_TRIANGLES"], ["glIndexi", 9], ["glVertex2f", 3, 2], ["glVertex2f", 6, 2],
        ["glVertex2f", 6, 4], ["glEnd"]],
    # llvmpipe samples the S3TC texels as decoded (nearest and linear, DXT1 RGBA's
    # transparent black blended)
    **{f"compressed_texture_{f:x}_{filt[3:].lower()}": [
        ["glBindTexture", "GL_TEXTURE_2D", 1],
        ["glCompressedTexImage2D", "GL_TEXTURE_2D", 0, f, 8, 8, 0, _blocks(f, 8, 8)],
        ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", filt],
        ["glTexParameteri", "GL_TEXTURE_2D", "GL_TEXTURE_MAG_FILTER", filt],
        ["glEnable", "GL_TEXTURE_2D"], ["glEnable", "GL_BLEND"],
        ["glBlendFunc", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"], ["glClearColor", 0.1, 0.2, 0.3, 1.0],
        ["glClear", "GL_COLOR_BUFFER_BIT"], ["glBegin", "GL_QUADS"],
        ["glTexCoord2f", 0, 0], ["glVertex2f", 0, 0], ["glTexCoord2f", 1, 0], ["glVertex2f", 6, 0],
        ["glTexCoord2f", 1, 1], ["glVertex2f", 6, 4], ["glTexCoord2f", 0, 1], ["glVertex2f", 0, 4], ["glEnd"]]
        for f in _BLOCK for filt in ("GL_NEAREST", "GL_LINEAR")},
    "clear_index_clears_nothing": [
        ["glClearIndex", 5.0], ["glIndexMask", 1], ["glClearColor", 0.2, 0.4, 0.6, 1.0],
        ["glClear", "GL_COLOR_BUFFER_BIT"]],
}


@pytest.fixture(scope="module")
def results():
    names = list(PROGRAMS)
    progs = [{"size": [4, 3], "ops": PROGRAMS[n]} for n in names]
    mesa_and_drawings = run_on_mesa(progs + [{"size": list(_DRAW_SIZE), "ops": _DRAW_PREFIX + ops + [["?err"], ["?pixels"]]}
                                             for ops in DRAWINGS.values()])
    ours = run_on_ours(progs)
    ours_drawn = run_on_ours([{"size": list(_DRAW_SIZE), "ops": _DRAW_PREFIX + ops + [["?err"], ["?pixels"]]}
                              for ops in DRAWINGS.values()])
    mesa = mesa_and_drawings[:len(names)]
    return ({n: (m, o) for n, m, o in zip(names, mesa, ours)},
            dict(zip(DRAWINGS, zip(mesa_and_drawings[len(names):], ours_drawn))))


@pytest.mark.parametrize("name", list(PROGRAMS))
def test_program_matches_mesa(results, name):
    mesa, ours = results[0][name]
    assert_same_results(mesa, ours, name, bool_is_int=True)


@pytest.mark.parametrize("name", list(DRAWINGS))
def test_drawing_matches_mesa(results, name):
    mesa, ours = results[1][name]
    assert_same_drawing(mesa, ours, _DRAW_SIZE, name, lsb=0)
    assert any(mesa[-1]["pixels"]), name        # (the program draws something)


def test_no_lecture_function_is_missing_but_multitexture_and_compressed_3d():
    """Every GL function PyOpenGL's namespace has is in pyfixedgl's, but multitexture and
    compressed 3D textures (other work)."""
    import pyfixedgl.GL as G
    from pyfixedgl.compat import _pyopengl_names as names
    missing = [f for f in names.GL_FUNCTIONS if not hasattr(G, f)]
    elsewhere = ("glActiveTexture", "glClientActiveTexture", "glMultiTexCoord", "glCompressedTexImage3D",
                 "glCompressedTexSubImage3D")
    assert [f for f in missing if not f.startswith(elsewhere)] == []


def test_imaging_functions_are_false_and_raise_null_function_error():
    """PyOpenGL's null functions are false in a boolean test (``if glColorTable:``)."""
    import pyfixedgl
    from pyfixedgl import GL
    from pyfixedgl.api.imaging import IMAGING
    pyfixedgl.Context(2, 2).make_current()
    for name in IMAGING:
        fn = getattr(GL, name)
        assert not fn, name
        with pytest.raises(GL.NullFunctionError, match=name):
            fn()


def test_errors_name_the_typed_and_integer_queries():
    import pyfixedgl
    from pyfixedgl import GL
    pyfixedgl.Context(2, 2).make_current()
    old = GL.ERROR_CHECKING
    GL.ERROR_CHECKING = True
    try:
        assert_raises_named(GL, ((GL.glGetLightiv, (GL.GL_LIGHT0 + 8, GL.GL_DIFFUSE), GL.GL_INVALID_ENUM),
                                (GL.glGetMaterialiv, (GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE), GL.GL_INVALID_ENUM),
                                (GL.glGetTexLevelParameterfv, (0x1234, 0, GL.GL_TEXTURE_WIDTH), GL.GL_INVALID_ENUM),
                                (GL.glPrioritizeTextures, (-1, [1], [0.5]), GL.GL_INVALID_VALUE),
                                (GL.glAreTexturesResident, ([0],), GL.GL_INVALID_VALUE),
                                (GL.glIndexPointer, (GL.GL_BYTE, 0, [1]), GL.GL_INVALID_ENUM),
                                (GL.glTexImage2Dub, (0x1234, 0, GL.GL_RGBA, 0, GL.GL_RGBA, np.zeros((1, 1, 4))),
                                 GL.GL_INVALID_ENUM),
                                (GL.glTexCoordPointers, ([[1, 2, 3, 4, 5]],), GL.GL_INVALID_VALUE),
                                (GL.glReadPixelsd, (0, 0, 1, 1, GL.GL_RGBA), GL.GL_INVALID_ENUM),
                                (GL.glCompressedTexImage1D, (GL.GL_TEXTURE_1D, 0, 0x83F0, 4, 0, b"12345678"),
                                 GL.GL_INVALID_ENUM),
                                (GL.glGetCompressedTexImage, (GL.GL_TEXTURE_2D, 0), GL.GL_INVALID_VALUE)))
    finally:
        GL.ERROR_CHECKING = old
