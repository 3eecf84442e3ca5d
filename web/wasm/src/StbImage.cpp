// stb_image's implementation, from Debian's header: natively it comes from Debian's libstb;
// here it is compiled into the module. Only the decoders a package's images use.
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_JPEG
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#include <stb_image.h>
