// The Polhemus FASTRAK serial protocol: data records, 16-bit items, host commands, replies, and
// a resynchronising host-side stream parser. Shared by the real adapter (hw/) and the byte-level
// emulator (models/devices/fastrak_emulator.h). Pure codec: no I/O, no clocks, no allocation
// beyond the vectors and strings it returns. Facts: docs/devices.md, "FASTRAK commands and
// replies", "FASTRAK records" and "FASTRAK 16-bit items".
//
// One header per job: fastrak_record.h (items, formats, record encoding, SI conversion),
// fastrak_commands.h (host commands), fastrak_replies.h (non-data records), fastrak_parser.h
// (the stream parser). Rotations are the spatial module's (components/geometry/spatial.h).
#pragma once

#include "components/devices/fastrak_commands.h"
#include "components/devices/fastrak_parser.h"
#include "components/devices/fastrak_record.h"
#include "components/devices/fastrak_replies.h"
