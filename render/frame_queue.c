/* frame_queue: a bounded single-producer single-consumer ring (mutex and
 * two condition variables), the consumer owning the video writer. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "frame_queue.h"
#include "png_write.h"

typedef struct slot {
    uint8_t *rgba;
    char png[1024];
} slot;

struct gs_frame_queue {
    int width, height, nslots;
    slot *slots;
    int head, count, closing, failed;
    pthread_mutex_t mu;
    pthread_cond_t not_empty, not_full;
    pthread_t worker;
    gs_video_writer *video;
    gs_error err;
    char codec[32];
};

static void *worker_main(void *arg)
{
    gs_frame_queue *q = arg;
    for (;;) {
        pthread_mutex_lock(&q->mu);
        while (q->count == 0 && !q->closing) pthread_cond_wait(&q->not_empty, &q->mu);
        if (q->count == 0 && q->closing) {
            pthread_mutex_unlock(&q->mu);
            return NULL;
        }
        slot *s = &q->slots[q->head];
        int failed = q->failed;
        pthread_mutex_unlock(&q->mu);

        gs_error e;
        memset(&e, 0, sizeof e);
        int rc = 0;
        if (!failed && q->video) rc = gs_video_writer_write(q->video, s->rgba, &e);
        if (!failed && rc == 0 && s->png[0]) rc = gs_png_write(s->png, s->rgba, q->width, q->height, -1, &e);

        pthread_mutex_lock(&q->mu);
        if (rc != 0 && !q->failed) {
            q->failed = 1;
            q->err = e;
        }
        q->head = (q->head + 1) % q->nslots;
        q->count--;
        pthread_cond_signal(&q->not_full);
        pthread_mutex_unlock(&q->mu);
    }
}

gs_frame_queue *gs_frame_queue_make(const gs_frame_queue_desc *d, gs_error *err)
{
    gs_frame_queue *q = calloc(1, sizeof *q);
    if (!q) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "out of memory");
        return NULL;
    }
    q->width = d->width;
    q->height = d->height;
    q->nslots = d->slots > 0 ? d->slots : 4;
    q->slots = calloc((size_t)q->nslots, sizeof *q->slots);
    for (int i = 0; q->slots && i < q->nslots; i++)
        if (!(q->slots[i].rgba = malloc((size_t)d->width * (size_t)d->height * 4))) break;
    if (!q->slots || !q->slots[q->nslots - 1].rgba) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "out of memory");
        goto fail;
    }
    if (d->video) {
        if (!(q->video = gs_video_writer_open(d->video, err))) goto fail;
        snprintf(q->codec, sizeof q->codec, "%s", gs_video_writer_codec(q->video));
    }
    pthread_mutex_init(&q->mu, NULL);
    pthread_cond_init(&q->not_empty, NULL);
    pthread_cond_init(&q->not_full, NULL);
    if (pthread_create(&q->worker, NULL, worker_main, q) != 0) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "cannot start the encoder thread");
        gs_video_writer_close(q->video, 1, NULL);
        q->video = NULL;
        goto fail;
    }
    return q;
fail:
    for (int i = 0; q->slots && i < q->nslots; i++) free(q->slots[i].rgba);
    free(q->slots);
    free(q);
    return NULL;
}

int gs_frame_queue_push(gs_frame_queue *q, const uint8_t *rgba, const char *png_path, gs_error *err)
{
    pthread_mutex_lock(&q->mu);
    while (q->count == q->nslots && !q->failed) pthread_cond_wait(&q->not_full, &q->mu);
    if (q->failed) {
        if (err) *err = q->err;
        pthread_mutex_unlock(&q->mu);
        return -1;
    }
    slot *s = &q->slots[(q->head + q->count) % q->nslots];
    pthread_mutex_unlock(&q->mu);
    /* the worker never touches a slot outside [head, head + count) */
    memcpy(s->rgba, rgba, (size_t)q->width * (size_t)q->height * 4);
    snprintf(s->png, sizeof s->png, "%s", png_path ? png_path : "");
    pthread_mutex_lock(&q->mu);
    q->count++;
    pthread_cond_signal(&q->not_empty);
    pthread_mutex_unlock(&q->mu);
    return 0;
}

int gs_frame_queue_finish(gs_frame_queue *q, int abort, gs_error *err)
{
    pthread_mutex_lock(&q->mu);
    q->closing = 1;
    if (abort) q->failed = q->failed ? q->failed : 2;
    pthread_cond_signal(&q->not_empty);
    pthread_mutex_unlock(&q->mu);
    pthread_join(q->worker, NULL);
    int rc = 0;
    if (q->failed == 1) {
        if (err) *err = q->err;
        rc = -1;
    }
    gs_error e;
    memset(&e, 0, sizeof e);
    if (gs_video_writer_close(q->video, abort || rc != 0, &e) != 0 && rc == 0) {
        if (err) *err = e;
        rc = -1;
    }
    for (int i = 0; i < q->nslots; i++) free(q->slots[i].rgba);
    free(q->slots);
    pthread_mutex_destroy(&q->mu);
    pthread_cond_destroy(&q->not_empty);
    pthread_cond_destroy(&q->not_full);
    free(q);
    return rc;
}

const char *gs_frame_queue_codec(const gs_frame_queue *q) { return q->codec; }
