//! GL's enumerants, with GL's own values (`GL_QUADS` is [`QUADS`]), so
//! that a port reads like the C and a wrong enumerant is GL's
//! `INVALID_ENUM`, not a compile error the C would not have had.

/// `GLenum`.
pub type GLenum = u32;
/// `GLbitfield`.
pub type GLbitfield = u32;

// Errors (GL 1.5 table 2.3).
pub const NO_ERROR: GLenum = 0;
pub const INVALID_ENUM: GLenum = 0x0500;
pub const INVALID_VALUE: GLenum = 0x0501;
pub const INVALID_OPERATION: GLenum = 0x0502;
pub const STACK_OVERFLOW: GLenum = 0x0503;
pub const STACK_UNDERFLOW: GLenum = 0x0504;
pub const OUT_OF_MEMORY: GLenum = 0x0505;

// Primitives.
pub const POINTS: GLenum = 0x0000;
pub const LINES: GLenum = 0x0001;
pub const LINE_LOOP: GLenum = 0x0002;
pub const LINE_STRIP: GLenum = 0x0003;
pub const TRIANGLES: GLenum = 0x0004;
pub const TRIANGLE_STRIP: GLenum = 0x0005;
pub const TRIANGLE_FAN: GLenum = 0x0006;
pub const QUADS: GLenum = 0x0007;
pub const QUAD_STRIP: GLenum = 0x0008;
pub const POLYGON: GLenum = 0x0009;

// Matrices.
pub const MATRIX_MODE: GLenum = 0x0BA0;
pub const MODELVIEW: GLenum = 0x1700;
pub const PROJECTION: GLenum = 0x1701;
pub const TEXTURE: GLenum = 0x1702;
pub const MODELVIEW_MATRIX: GLenum = 0x0BA6;
pub const PROJECTION_MATRIX: GLenum = 0x0BA7;
pub const TEXTURE_MATRIX: GLenum = 0x0BA8;
pub const MODELVIEW_STACK_DEPTH: GLenum = 0x0BA3;
pub const PROJECTION_STACK_DEPTH: GLenum = 0x0BA4;
pub const TEXTURE_STACK_DEPTH: GLenum = 0x0BA5;
pub const MAX_MODELVIEW_STACK_DEPTH: GLenum = 0x0D36;
pub const MAX_PROJECTION_STACK_DEPTH: GLenum = 0x0D38;
pub const MAX_TEXTURE_STACK_DEPTH: GLenum = 0x0D39;
pub const VIEWPORT: GLenum = 0x0BA2;

// Clear.
pub const DEPTH_BUFFER_BIT: GLbitfield = 0x0100;
pub const STENCIL_BUFFER_BIT: GLbitfield = 0x0400;
pub const COLOR_BUFFER_BIT: GLbitfield = 0x4000;
pub const COLOR_CLEAR_VALUE: GLenum = 0x0C22;
pub const DEPTH_CLEAR_VALUE: GLenum = 0x0B73;

// Capabilities.
pub const CULL_FACE: GLenum = 0x0B44;
pub const LIGHTING: GLenum = 0x0B50;
pub const COLOR_MATERIAL: GLenum = 0x0B57;
pub const DEPTH_TEST: GLenum = 0x0B71;
pub const STENCIL_TEST: GLenum = 0x0B90;
pub const NORMALIZE: GLenum = 0x0BA1;
pub const ALPHA_TEST: GLenum = 0x0BC0;
pub const DITHER: GLenum = 0x0BD0;
pub const BLEND: GLenum = 0x0BE2;
pub const SCISSOR_TEST: GLenum = 0x0C11;
pub const TEXTURE_GEN_S: GLenum = 0x0C60;
pub const TEXTURE_GEN_T: GLenum = 0x0C61;
pub const TEXTURE_GEN_R: GLenum = 0x0C62;
pub const TEXTURE_GEN_Q: GLenum = 0x0C63;
pub const TEXTURE_2D: GLenum = 0x0DE1;
pub const POLYGON_OFFSET_FILL: GLenum = 0x8037;
pub const RESCALE_NORMAL: GLenum = 0x803A;
pub const MULTISAMPLE: GLenum = 0x809D;
pub const TEXTURE_CUBE_MAP: GLenum = 0x8513;
/// GL 3.2's seamless cube-map filtering (off by default, as there).
pub const TEXTURE_CUBE_MAP_SEAMLESS: GLenum = 0x884F;
pub const LIGHT0: GLenum = 0x4000;
pub const LIGHT1: GLenum = 0x4001;
pub const LIGHT2: GLenum = 0x4002;
pub const LIGHT3: GLenum = 0x4003;
pub const LIGHT4: GLenum = 0x4004;
pub const LIGHT5: GLenum = 0x4005;
pub const LIGHT6: GLenum = 0x4006;
pub const LIGHT7: GLenum = 0x4007;

// Comparison functions.
pub const NEVER: GLenum = 0x0200;
pub const LESS: GLenum = 0x0201;
pub const EQUAL: GLenum = 0x0202;
pub const LEQUAL: GLenum = 0x0203;
pub const GREATER: GLenum = 0x0204;
pub const NOTEQUAL: GLenum = 0x0205;
pub const GEQUAL: GLenum = 0x0206;
pub const ALWAYS: GLenum = 0x0207;

// Faces and shading.
pub const FRONT: GLenum = 0x0404;
pub const BACK: GLenum = 0x0405;
pub const FRONT_AND_BACK: GLenum = 0x0408;
pub const CW: GLenum = 0x0900;
pub const CCW: GLenum = 0x0901;
pub const FLAT: GLenum = 0x1D00;
pub const SMOOTH: GLenum = 0x1D01;

// Blend factors.
pub const ZERO: GLenum = 0;
pub const ONE: GLenum = 1;
pub const SRC_COLOR: GLenum = 0x0300;
pub const ONE_MINUS_SRC_COLOR: GLenum = 0x0301;
pub const SRC_ALPHA: GLenum = 0x0302;
pub const ONE_MINUS_SRC_ALPHA: GLenum = 0x0303;
pub const DST_ALPHA: GLenum = 0x0304;
pub const ONE_MINUS_DST_ALPHA: GLenum = 0x0305;
pub const DST_COLOR: GLenum = 0x0306;
pub const ONE_MINUS_DST_COLOR: GLenum = 0x0307;
pub const SRC_ALPHA_SATURATE: GLenum = 0x0308;

// Textures.
pub const TEXTURE_BORDER_COLOR: GLenum = 0x1004;
pub const TEXTURE_MAG_FILTER: GLenum = 0x2800;
pub const TEXTURE_MIN_FILTER: GLenum = 0x2801;
pub const TEXTURE_WRAP_S: GLenum = 0x2802;
pub const TEXTURE_WRAP_T: GLenum = 0x2803;
pub const TEXTURE_WRAP_R: GLenum = 0x8072;
pub const TEXTURE_MIN_LOD: GLenum = 0x813A;
pub const TEXTURE_MAX_LOD: GLenum = 0x813B;
pub const TEXTURE_BASE_LEVEL: GLenum = 0x813C;
pub const TEXTURE_MAX_LEVEL: GLenum = 0x813D;
pub const TEXTURE_LOD_BIAS: GLenum = 0x8501;
pub const TEXTURE_BINDING_2D: GLenum = 0x8069;
pub const NEAREST: GLenum = 0x2600;
pub const LINEAR: GLenum = 0x2601;
pub const NEAREST_MIPMAP_NEAREST: GLenum = 0x2700;
pub const LINEAR_MIPMAP_NEAREST: GLenum = 0x2701;
pub const NEAREST_MIPMAP_LINEAR: GLenum = 0x2702;
pub const LINEAR_MIPMAP_LINEAR: GLenum = 0x2703;
pub const CLAMP: GLenum = 0x2900;
pub const REPEAT: GLenum = 0x2901;
pub const CLAMP_TO_BORDER: GLenum = 0x812D;
pub const CLAMP_TO_EDGE: GLenum = 0x812F;
pub const MIRRORED_REPEAT: GLenum = 0x8370;
pub const TEXTURE_CUBE_MAP_POSITIVE_X: GLenum = 0x8515;
pub const TEXTURE_CUBE_MAP_NEGATIVE_X: GLenum = 0x8516;
pub const TEXTURE_CUBE_MAP_POSITIVE_Y: GLenum = 0x8517;
pub const TEXTURE_CUBE_MAP_NEGATIVE_Y: GLenum = 0x8518;
pub const TEXTURE_CUBE_MAP_POSITIVE_Z: GLenum = 0x8519;
pub const TEXTURE_CUBE_MAP_NEGATIVE_Z: GLenum = 0x851A;
pub const TEXTURE0: GLenum = 0x84C0;
pub const MAX_TEXTURE_UNITS: GLenum = 0x84E2;
pub const MAX_TEXTURE_SIZE: GLenum = 0x0D33;

// Pixel formats and types.
pub const DEPTH_COMPONENT: GLenum = 0x1902;
pub const ALPHA: GLenum = 0x1906;
pub const RGB: GLenum = 0x1907;
pub const RGBA: GLenum = 0x1908;
pub const LUMINANCE: GLenum = 0x1909;
pub const LUMINANCE_ALPHA: GLenum = 0x190A;
pub const INTENSITY: GLenum = 0x8049;
pub const RGB8: GLenum = 0x8051;
pub const RGBA8: GLenum = 0x8058;
pub const BGR: GLenum = 0x80E0;
pub const BGRA: GLenum = 0x80E1;
pub const UNSIGNED_BYTE: GLenum = 0x1401;
pub const FLOAT: GLenum = 0x1406;
pub const UNPACK_ALIGNMENT: GLenum = 0x0CF5;
pub const PACK_ALIGNMENT: GLenum = 0x0D05;

// Texture environment.
pub const TEXTURE_ENV: GLenum = 0x2300;
pub const TEXTURE_ENV_MODE: GLenum = 0x2200;
pub const TEXTURE_ENV_COLOR: GLenum = 0x2201;
pub const TEXTURE_FILTER_CONTROL: GLenum = 0x8500;
pub const ADD: GLenum = 0x0104;
pub const REPLACE: GLenum = 0x1E01;
pub const MODULATE: GLenum = 0x2100;
pub const DECAL: GLenum = 0x2101;

// Texture-coordinate generation.
pub const S: GLenum = 0x2000;
pub const T: GLenum = 0x2001;
pub const R: GLenum = 0x2002;
pub const Q: GLenum = 0x2003;
pub const EYE_LINEAR: GLenum = 0x2400;
pub const OBJECT_LINEAR: GLenum = 0x2401;
pub const SPHERE_MAP: GLenum = 0x2402;
pub const TEXTURE_GEN_MODE: GLenum = 0x2500;
pub const OBJECT_PLANE: GLenum = 0x2501;
pub const EYE_PLANE: GLenum = 0x2502;
pub const NORMAL_MAP: GLenum = 0x8511;
pub const REFLECTION_MAP: GLenum = 0x8512;

// Lighting.
pub const AMBIENT: GLenum = 0x1200;
pub const DIFFUSE: GLenum = 0x1201;
pub const SPECULAR: GLenum = 0x1202;
pub const POSITION: GLenum = 0x1203;
pub const SPOT_DIRECTION: GLenum = 0x1204;
pub const SPOT_EXPONENT: GLenum = 0x1205;
pub const SPOT_CUTOFF: GLenum = 0x1206;
pub const CONSTANT_ATTENUATION: GLenum = 0x1207;
pub const LINEAR_ATTENUATION: GLenum = 0x1208;
pub const QUADRATIC_ATTENUATION: GLenum = 0x1209;
pub const EMISSION: GLenum = 0x1600;
pub const SHININESS: GLenum = 0x1601;
pub const AMBIENT_AND_DIFFUSE: GLenum = 0x1602;
pub const LIGHT_MODEL_LOCAL_VIEWER: GLenum = 0x0B51;
pub const LIGHT_MODEL_TWO_SIDE: GLenum = 0x0B52;
pub const LIGHT_MODEL_AMBIENT: GLenum = 0x0B53;
pub const LIGHT_MODEL_COLOR_CONTROL: GLenum = 0x81F8;
pub const SINGLE_COLOR: GLenum = 0x81F9;
pub const SEPARATE_SPECULAR_COLOR: GLenum = 0x81FA;

// Hints (accepted and ignored: baft always interpolates perspective-correctly).
pub const PERSPECTIVE_CORRECTION_HINT: GLenum = 0x0C50;
pub const DONT_CARE: GLenum = 0x1100;
pub const FASTEST: GLenum = 0x1101;
pub const NICEST: GLenum = 0x1102;

// Booleans, as GL passes them to the integer calls.
pub const FALSE: i32 = 0;
pub const TRUE: i32 = 1;

// Depth textures (GL 1.4, ARB_depth_texture and ARB_shadow).
pub const NONE: GLenum = 0;
pub const DEPTH_TEXTURE_MODE: GLenum = 0x884B;
pub const TEXTURE_COMPARE_MODE: GLenum = 0x884C;
pub const TEXTURE_COMPARE_FUNC: GLenum = 0x884D;
pub const COMPARE_R_TO_TEXTURE: GLenum = 0x884E;
