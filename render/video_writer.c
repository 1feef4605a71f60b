/* video_writer: the FFmpeg 5.1 encode/mux sequence, following the pitfall
 * list of the shared rendering notes (framerate and time base, global
 * header, parameters after open, pts rescaled after the header, flush,
 * even sizes, colour tags). */
#define _POSIX_C_SOURCE 200809L
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "video_writer.h"

struct gs_video_writer {
    AVFormatContext *oc;
    AVStream *st;
    AVCodecContext *c;
    AVFrame *frame;
    AVPacket *pkt;
    struct SwsContext *sws;
    int64_t next_pts;
    int width, height;
    char path[1024], tmp[1100];
    char codec[32];
    int header_written;
};

static int av_fail(gs_error *err, const char *path, const char *what, int code)
{
    char buf[128];
    av_strerror(code, buf, sizeof buf);
    return gs_error_set(err, GS_ERR_IO, path, 0, "", "%s: %s", what, buf);
}

static void destroy(gs_video_writer *w)
{
    if (w->oc && !(w->oc->oformat->flags & AVFMT_NOFILE) && w->oc->pb) avio_closep(&w->oc->pb);
    avformat_free_context(w->oc);
    avcodec_free_context(&w->c);
    av_frame_free(&w->frame);
    av_packet_free(&w->pkt);
    sws_freeContext(w->sws);
    free(w);
}

static const AVCodec *pick_encoder(const char *name, char *used, size_t n)
{
    const AVCodec *codec = NULL;
    if (name && name[0] && strcmp(name, "libx264") != 0) {
        codec = avcodec_find_encoder_by_name(name);
    } else {
        codec = avcodec_find_encoder_by_name("libx264");
        if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
    }
    if (codec) snprintf(used, n, "%s", codec->name);
    return codec;
}

static int setup_codec(gs_video_writer *w, const gs_video_desc *d, const AVCodec *codec, gs_error *err)
{
    AVCodecContext *c = w->c = avcodec_alloc_context3(codec);
    if (!c) return gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "out of memory");
    c->width = d->width;
    c->height = d->height;
    c->time_base = (AVRational){1, d->fps};
    c->framerate = (AVRational){d->fps, 1};
    c->pix_fmt = AV_PIX_FMT_YUV420P;
    c->gop_size = d->fps * 2;
    c->thread_count = d->threads;
    c->color_range = AVCOL_RANGE_MPEG;
    c->colorspace = AVCOL_SPC_BT709;
    c->color_primaries = AVCOL_PRI_BT709;
    c->color_trc = AVCOL_TRC_BT709;
    int crf = d->crf > 0 ? d->crf : 20;
    if (!strcmp(codec->name, "libx264")) {
        char buf[16];
        snprintf(buf, sizeof buf, "%d", crf);
        av_opt_set(c->priv_data, "crf", buf, 0);
        av_opt_set(c->priv_data, "preset", d->preset && d->preset[0] ? d->preset : "veryfast", 0);
        c->profile = FF_PROFILE_H264_HIGH;
    } else {
        /* mpeg4: fixed quantiser roughly matching the CRF's quality */
        c->flags |= AV_CODEC_FLAG_QSCALE;
        int q = crf / 6 < 2 ? 2 : crf / 6;
        c->global_quality = FF_QP2LAMBDA * q;
    }
    if (w->oc->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    int rc = avcodec_open2(c, codec, NULL);
    if (rc < 0) return av_fail(err, w->path, "cannot open the video encoder", rc);
    if ((rc = avcodec_parameters_from_context(w->st->codecpar, c)) < 0)
        return av_fail(err, w->path, "codec parameters", rc);
    w->st->time_base = c->time_base;
    w->st->avg_frame_rate = c->framerate;
    return 0;
}

gs_video_writer *gs_video_writer_open(const gs_video_desc *d, gs_error *err)
{
    if (d->width % 2 || d->height % 2 || d->width <= 0 || d->height <= 0 || d->fps <= 0) {
        gs_error_set(err, GS_ERR_INPUT, d->path, 0, "render.width",
                     "video size %d x %d at %d fps: width and height must be even and fps > 0", d->width, d->height,
                     d->fps);
        return NULL;
    }
    /* x264 prints its settings and statistics at the default level; keep
     * stderr for the progress bar and real errors */
    if (av_log_get_level() > AV_LOG_ERROR) av_log_set_level(AV_LOG_ERROR);
    gs_video_writer *w = calloc(1, sizeof *w);
    if (!w) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "out of memory");
        return NULL;
    }
    w->width = d->width;
    w->height = d->height;
    snprintf(w->path, sizeof w->path, "%s", d->path);
    snprintf(w->tmp, sizeof w->tmp, "%s.tmp", d->path);
    const AVCodec *codec = pick_encoder(d->codec, w->codec, sizeof w->codec);
    if (!codec) {
        gs_error_set(err, GS_ERR_INPUT, "", 0, "render.codec", "no video encoder named '%s'", d->codec);
        goto fail;
    }
    int rc = avformat_alloc_output_context2(&w->oc, NULL, "mp4", w->tmp);
    if (rc < 0 || !w->oc) {
        av_fail(err, w->path, "cannot set up the MP4 muxer", rc);
        goto fail;
    }
    w->st = avformat_new_stream(w->oc, NULL);
    w->frame = av_frame_alloc();
    w->pkt = av_packet_alloc();
    if (!w->st || !w->frame || !w->pkt) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "out of memory");
        goto fail;
    }
    if (setup_codec(w, d, codec, err) != 0) goto fail;
    w->frame->format = AV_PIX_FMT_YUV420P;
    w->frame->width = d->width;
    w->frame->height = d->height;
    w->frame->color_range = AVCOL_RANGE_MPEG;
    w->frame->colorspace = AVCOL_SPC_BT709;
    if ((rc = av_frame_get_buffer(w->frame, 0)) < 0) {
        av_fail(err, w->path, "frame buffer", rc);
        goto fail;
    }
    w->sws = sws_getContext(d->width, d->height, AV_PIX_FMT_RGBA, d->width, d->height, AV_PIX_FMT_YUV420P, SWS_BICUBIC,
                            NULL, NULL, NULL);
    if (!w->sws) {
        gs_error_set(err, GS_ERR_INTERNAL, "", 0, "", "swscale context");
        goto fail;
    }
    /* RGB -> BT.709 limited range, matching the tags */
    const int *coefs = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(w->sws, coefs, 1, coefs, 0, 0, 1 << 16, 1 << 16);
    if ((rc = avio_open(&w->oc->pb, w->tmp, AVIO_FLAG_WRITE)) < 0) {
        av_fail(err, w->path, "cannot write", rc);
        goto fail;
    }
    AVDictionary *opts = NULL;
    av_dict_set(&opts, "movflags", "+faststart", 0);
    rc = avformat_write_header(w->oc, &opts);
    av_dict_free(&opts);
    if (rc < 0) {
        av_fail(err, w->path, "cannot write the MP4 header", rc);
        goto fail;
    }
    w->header_written = 1;
    return w;
fail:
    if (w->oc && w->oc->pb) {
        avio_closep(&w->oc->pb);
        remove(w->tmp);
    }
    destroy(w);
    return NULL;
}

/* Sends one frame (or NULL to flush) and writes every packet that comes out. */
static int encode(gs_video_writer *w, AVFrame *f, gs_error *err)
{
    int rc = avcodec_send_frame(w->c, f);
    if (rc < 0) return av_fail(err, w->path, "encoding failed", rc);
    for (;;) {
        rc = avcodec_receive_packet(w->c, w->pkt);
        if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return 0;
        if (rc < 0) return av_fail(err, w->path, "encoding failed", rc);
        av_packet_rescale_ts(w->pkt, w->c->time_base, w->st->time_base);
        w->pkt->stream_index = w->st->index;
        rc = av_interleaved_write_frame(w->oc, w->pkt);
        if (rc < 0) return av_fail(err, w->path, "cannot write video", rc);
    }
}

int gs_video_writer_write(gs_video_writer *w, const uint8_t *rgba, gs_error *err)
{
    int rc = av_frame_make_writable(w->frame);
    if (rc < 0) return av_fail(err, w->path, "frame buffer", rc);
    const uint8_t *src[1] = {rgba};
    int stride[1] = {w->width * 4};
    sws_scale(w->sws, src, stride, 0, w->height, w->frame->data, w->frame->linesize);
    w->frame->pts = w->next_pts++;
    return encode(w, w->frame, err);
}

int gs_video_writer_close(gs_video_writer *w, int abort, gs_error *err)
{
    if (!w) return 0;
    int rc = 0;
    if (!abort) {
        rc = encode(w, NULL, err);
        if (rc == 0 && av_write_trailer(w->oc) < 0)
            rc = gs_error_set(err, GS_ERR_IO, w->path, 0, "", "cannot finish the MP4 file");
    }
    if (w->oc->pb) avio_closep(&w->oc->pb);
    if (abort || rc != 0)
        remove(w->tmp);
    else if (rename(w->tmp, w->path) != 0)
        rc = gs_error_set(err, GS_ERR_IO, w->path, 0, "", "cannot rename %s into place", w->tmp);
    destroy(w);
    return rc;
}

const char *gs_video_writer_codec(const gs_video_writer *w) { return w->codec; }

int gs_video_codec_available(const char *name)
{
    char used[32];
    return pick_encoder(name, used, sizeof used) != NULL;
}
