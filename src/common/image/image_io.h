// Every image file rastray reads and writes, in one include: 8-bit images and sRGB (image8.h, srgb.h), PNG
// (png_file.h), depth as PFM or EXR (depth_file.h). Every write goes to a hidden staging folder beside the
// target and is renamed into place (file_bytes.h), so a failed write never leaves a half-written file.
#pragma once
#include "common/image/depth_file.h"
#include "common/image/file_bytes.h"
#include "common/image/image8.h"
#include "common/image/png_file.h"
#include "common/image/srgb.h"
