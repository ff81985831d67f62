//! GL's enumerants, with GL's own values (`GL_QUADS` is [`QUADS`]), so
//! that a port reads like the C and a wrong enumerant is GL's
//! `INVALID_ENUM`, not a compile error the C would not have had.

/// `GLenum`.
pub type GLenum = u32;
/// `GLbitfield`.
pub type GLbitfield = u32;

/// Declares each enumerant as a constant and [`enum_by_name`] to look
/// them up by their C names (without `GL_`), as GL programs written as text
/// name them.
macro_rules! gl_enums {
    ($($(#[$doc:meta])* $name:ident = $value:expr,)*) => {
        $($(#[$doc])* pub const $name: GLenum = $value;)*

        /// The enumerant named `name` (its C name without `GL_`).
        pub fn enum_by_name(name: &str) -> Option<GLenum> {
            match name {
                $(stringify!($name) => Some($name),)*
                _ => None,
            }
        }
    };
}

gl_enums! {
    // Errors (GL 1.5 table 2.3).
    NO_ERROR = 0,
    INVALID_ENUM = 0x0500,
    INVALID_VALUE = 0x0501,
    INVALID_OPERATION = 0x0502,
    STACK_OVERFLOW = 0x0503,
    STACK_UNDERFLOW = 0x0504,
    OUT_OF_MEMORY = 0x0505,

    // Primitives.
    POINTS = 0x0000,
    LINES = 0x0001,
    LINE_LOOP = 0x0002,
    LINE_STRIP = 0x0003,
    TRIANGLES = 0x0004,
    TRIANGLE_STRIP = 0x0005,
    TRIANGLE_FAN = 0x0006,
    QUADS = 0x0007,
    QUAD_STRIP = 0x0008,
    POLYGON = 0x0009,

    // Matrices.
    MATRIX_MODE = 0x0BA0,
    MODELVIEW = 0x1700,
    PROJECTION = 0x1701,
    TEXTURE = 0x1702,
    MODELVIEW_MATRIX = 0x0BA6,
    PROJECTION_MATRIX = 0x0BA7,
    TEXTURE_MATRIX = 0x0BA8,
    MODELVIEW_STACK_DEPTH = 0x0BA3,
    PROJECTION_STACK_DEPTH = 0x0BA4,
    TEXTURE_STACK_DEPTH = 0x0BA5,
    MAX_MODELVIEW_STACK_DEPTH = 0x0D36,
    MAX_PROJECTION_STACK_DEPTH = 0x0D38,
    MAX_TEXTURE_STACK_DEPTH = 0x0D39,
    VIEWPORT = 0x0BA2,

    // Clear.
    DEPTH_BUFFER_BIT = 0x0100,
    STENCIL_BUFFER_BIT = 0x0400,
    COLOR_BUFFER_BIT = 0x4000,
    COLOR_CLEAR_VALUE = 0x0C22,
    DEPTH_CLEAR_VALUE = 0x0B73,

    // Capabilities.
    CULL_FACE = 0x0B44,
    LIGHTING = 0x0B50,
    COLOR_MATERIAL = 0x0B57,
    DEPTH_TEST = 0x0B71,
    STENCIL_TEST = 0x0B90,
    NORMALIZE = 0x0BA1,
    ALPHA_TEST = 0x0BC0,
    DITHER = 0x0BD0,
    BLEND = 0x0BE2,
    SCISSOR_TEST = 0x0C11,
    TEXTURE_GEN_S = 0x0C60,
    TEXTURE_GEN_T = 0x0C61,
    TEXTURE_GEN_R = 0x0C62,
    TEXTURE_GEN_Q = 0x0C63,
    TEXTURE_2D = 0x0DE1,
    POLYGON_OFFSET_FILL = 0x8037,
    RESCALE_NORMAL = 0x803A,
    MULTISAMPLE = 0x809D,
    TEXTURE_CUBE_MAP = 0x8513,
    /// GL 3.2's seamless cube-map filtering (off by default, as there).
    TEXTURE_CUBE_MAP_SEAMLESS = 0x884F,
    LIGHT0 = 0x4000,
    LIGHT1 = 0x4001,
    LIGHT2 = 0x4002,
    LIGHT3 = 0x4003,
    LIGHT4 = 0x4004,
    LIGHT5 = 0x4005,
    LIGHT6 = 0x4006,
    LIGHT7 = 0x4007,

    // Comparison functions.
    NEVER = 0x0200,
    LESS = 0x0201,
    EQUAL = 0x0202,
    LEQUAL = 0x0203,
    GREATER = 0x0204,
    NOTEQUAL = 0x0205,
    GEQUAL = 0x0206,
    ALWAYS = 0x0207,

    // Faces and shading.
    FRONT = 0x0404,
    BACK = 0x0405,
    FRONT_AND_BACK = 0x0408,
    CW = 0x0900,
    CCW = 0x0901,
    FLAT = 0x1D00,
    SMOOTH = 0x1D01,

    // Blend factors.
    ZERO = 0,
    ONE = 1,
    SRC_COLOR = 0x0300,
    ONE_MINUS_SRC_COLOR = 0x0301,
    SRC_ALPHA = 0x0302,
    ONE_MINUS_SRC_ALPHA = 0x0303,
    DST_ALPHA = 0x0304,
    ONE_MINUS_DST_ALPHA = 0x0305,
    DST_COLOR = 0x0306,
    ONE_MINUS_DST_COLOR = 0x0307,
    SRC_ALPHA_SATURATE = 0x0308,

    // Textures.
    TEXTURE_BORDER_COLOR = 0x1004,
    TEXTURE_MAG_FILTER = 0x2800,
    TEXTURE_MIN_FILTER = 0x2801,
    TEXTURE_WRAP_S = 0x2802,
    TEXTURE_WRAP_T = 0x2803,
    TEXTURE_WRAP_R = 0x8072,
    TEXTURE_MIN_LOD = 0x813A,
    TEXTURE_MAX_LOD = 0x813B,
    TEXTURE_BASE_LEVEL = 0x813C,
    TEXTURE_MAX_LEVEL = 0x813D,
    TEXTURE_LOD_BIAS = 0x8501,
    TEXTURE_BINDING_2D = 0x8069,
    NEAREST = 0x2600,
    LINEAR = 0x2601,
    NEAREST_MIPMAP_NEAREST = 0x2700,
    LINEAR_MIPMAP_NEAREST = 0x2701,
    NEAREST_MIPMAP_LINEAR = 0x2702,
    LINEAR_MIPMAP_LINEAR = 0x2703,
    CLAMP = 0x2900,
    REPEAT = 0x2901,
    CLAMP_TO_BORDER = 0x812D,
    CLAMP_TO_EDGE = 0x812F,
    MIRRORED_REPEAT = 0x8370,
    TEXTURE_CUBE_MAP_POSITIVE_X = 0x8515,
    TEXTURE_CUBE_MAP_NEGATIVE_X = 0x8516,
    TEXTURE_CUBE_MAP_POSITIVE_Y = 0x8517,
    TEXTURE_CUBE_MAP_NEGATIVE_Y = 0x8518,
    TEXTURE_CUBE_MAP_POSITIVE_Z = 0x8519,
    TEXTURE_CUBE_MAP_NEGATIVE_Z = 0x851A,
    TEXTURE0 = 0x84C0,
    MAX_TEXTURE_UNITS = 0x84E2,
    MAX_TEXTURE_SIZE = 0x0D33,

    // Pixel formats and types.
    DEPTH_COMPONENT = 0x1902,
    ALPHA = 0x1906,
    RGB = 0x1907,
    RGBA = 0x1908,
    LUMINANCE = 0x1909,
    LUMINANCE_ALPHA = 0x190A,
    INTENSITY = 0x8049,
    RGB8 = 0x8051,
    RGBA8 = 0x8058,
    BGR = 0x80E0,
    BGRA = 0x80E1,
    UNSIGNED_BYTE = 0x1401,
    FLOAT = 0x1406,
    UNPACK_ALIGNMENT = 0x0CF5,
    PACK_ALIGNMENT = 0x0D05,

    // Texture environment.
    TEXTURE_ENV = 0x2300,
    TEXTURE_ENV_MODE = 0x2200,
    TEXTURE_ENV_COLOR = 0x2201,
    TEXTURE_FILTER_CONTROL = 0x8500,
    ADD = 0x0104,
    REPLACE = 0x1E01,
    MODULATE = 0x2100,
    DECAL = 0x2101,

    // Texture-coordinate generation.
    S = 0x2000,
    T = 0x2001,
    R = 0x2002,
    Q = 0x2003,
    EYE_LINEAR = 0x2400,
    OBJECT_LINEAR = 0x2401,
    SPHERE_MAP = 0x2402,
    TEXTURE_GEN_MODE = 0x2500,
    OBJECT_PLANE = 0x2501,
    EYE_PLANE = 0x2502,
    NORMAL_MAP = 0x8511,
    REFLECTION_MAP = 0x8512,

    // Lighting.
    AMBIENT = 0x1200,
    DIFFUSE = 0x1201,
    SPECULAR = 0x1202,
    POSITION = 0x1203,
    SPOT_DIRECTION = 0x1204,
    SPOT_EXPONENT = 0x1205,
    SPOT_CUTOFF = 0x1206,
    CONSTANT_ATTENUATION = 0x1207,
    LINEAR_ATTENUATION = 0x1208,
    QUADRATIC_ATTENUATION = 0x1209,
    EMISSION = 0x1600,
    SHININESS = 0x1601,
    AMBIENT_AND_DIFFUSE = 0x1602,
    LIGHT_MODEL_LOCAL_VIEWER = 0x0B51,
    LIGHT_MODEL_TWO_SIDE = 0x0B52,
    LIGHT_MODEL_AMBIENT = 0x0B53,
    LIGHT_MODEL_COLOR_CONTROL = 0x81F8,
    SINGLE_COLOR = 0x81F9,
    SEPARATE_SPECULAR_COLOR = 0x81FA,

    // Hints (accepted and ignored: baft always interpolates perspective-correctly).
    PERSPECTIVE_CORRECTION_HINT = 0x0C50,
    DONT_CARE = 0x1100,
    FASTEST = 0x1101,
    NICEST = 0x1102,

    // Depth textures (GL 1.4, ARB_depth_texture and ARB_shadow).
    NONE = 0,
    DEPTH_TEXTURE_MODE = 0x884B,
    TEXTURE_COMPARE_MODE = 0x884C,
    TEXTURE_COMPARE_FUNC = 0x884D,
    COMPARE_R_TO_TEXTURE = 0x884E,

    // More texture units.
    TEXTURE1 = 0x84C1,
    TEXTURE2 = 0x84C2,
    TEXTURE3 = 0x84C3,

    // Constant blend factors (GL 1.4's imaging subset).
    CONSTANT_COLOR = 0x8001,
    ONE_MINUS_CONSTANT_COLOR = 0x8002,
    CONSTANT_ALPHA = 0x8003,
    ONE_MINUS_CONSTANT_ALPHA = 0x8004,

    // Stencil operations (REPLACE, ZERO are above).
    INVERT = 0x150A,
    KEEP = 0x1E00,
    INCR = 0x1E02,
    DECR = 0x1E03,
}

// Booleans, as GL passes them to the integer calls.
pub const FALSE: i32 = 0;
pub const TRUE: i32 = 1;
