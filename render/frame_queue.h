/* frame_queue: overlaps output with rendering. The renderer pushes finished
 * frames into a small ring; one worker thread encodes them into the MP4 and
 * writes the PNGs, in frame order. Pushing blocks only when the ring is full. */
#ifndef GS_FRAME_QUEUE_H
#define GS_FRAME_QUEUE_H

#include <stdint.h>

#include "../sim/error.h"
#include "video_writer.h"

typedef struct gs_frame_queue_desc {
    int width, height;
    int slots;                  /* ring size; 0 -> 4 */
    const gs_video_desc *video; /* NULL: no video */
} gs_frame_queue_desc;

typedef struct gs_frame_queue gs_frame_queue;

gs_frame_queue *gs_frame_queue_make(const gs_frame_queue_desc *desc, gs_error *err);
/* Copies rgba; png_path (may be NULL) receives this frame as a PNG. Returns
 * -1 with err if the worker has already failed. */
int gs_frame_queue_push(gs_frame_queue *q, const uint8_t *rgba, const char *png_path, gs_error *err);
/* Waits for the worker, closes the video (abort = 1 removes it), frees q.
 * Returns the first error of the worker, if any. */
int gs_frame_queue_finish(gs_frame_queue *q, int abort, gs_error *err);
const char *gs_frame_queue_codec(const gs_frame_queue *q);

#endif
