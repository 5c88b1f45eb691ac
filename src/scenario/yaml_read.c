/* yaml_read.c — the hardened reading of a YAML file, shared by scenarios (load.c) and
 * sweep files (sweep_file.c) (yaml_read.h).
 *
 * A file is read whole, up to LASR_YAML_MAX_BYTES; a folder, a larger file or one with
 * NUL bytes is refused.  Before libyaml builds its (recursive) document tree, the text is
 * scanned for flow nesting deeper than LASR_YAML_MAX_DEPTH, so that hostile input cannot
 * exhaust the stack, and then run through libyaml's event parser once, which refuses what
 * these files have no use for and could only mislead: anchors and aliases (an alias would
 * share one value between keys and report errors at the anchor's position; an alias bomb
 * stays harmless either way), explicit tags (`!!python/object`, `!!str 5`: the schema
 * alone decides types), block nesting deeper than LASR_YAML_MAX_DEPTH, and a second
 * document.  Every refusal names file:line:column. */
#include "scenario_impl.h"

#include "lasr/yaml_read.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Line and column of the first flow nesting deeper than the limit, or 0. */
static int too_deep(const char *text, size_t len, size_t *line, size_t *col)
{
    int depth = 0;
    char quote = 0;
    size_t ln = 1, cl = 1;
    for (size_t i = 0; i < len; i++, cl++) {
        char c = text[i];
        if (c == '\n') {
            ln++;
            cl = 0;
            if (quote == 0)
                continue;
        }
        if (quote) {
            if (c == quote)
                quote = 0;
            continue;
        }
        if (c == '#') { /* comment to end of line */
            while (i + 1 < len && text[i + 1] != '\n')
                i++;
            continue;
        }
        if (c == '"' || c == '\'')
            quote = c;
        else if (c == '[' || c == '{') {
            if (++depth > LASR_YAML_MAX_DEPTH) {
                *line = ln;
                *col = cl;
                return 1;
            }
        } else if ((c == ']' || c == '}') && depth > 0)
            depth--;
    }
    return 0;
}

/* Line and column (1-based) of byte `offset` of `text`: libyaml's reader errors (bad
 * UTF-8) carry only an offset. */
static void offset_mark(const char *text, size_t len, size_t offset, size_t *line, size_t *col)
{
    *line = 1;
    *col = 1;
    for (size_t i = 0; i < offset && i < len; i++) {
        if (text[i] == '\n') {
            (*line)++;
            *col = 1;
        } else if (((unsigned char)text[i] & 0xC0) != 0x80) {
            (*col)++;
        }
    }
}

static int syntax_error(lasr_ctx *ctx, const yaml_parser_t *parser, const char *text, size_t len,
                        const char *name)
{
    size_t line = parser->problem_mark.line + 1, col = parser->problem_mark.column + 1;
    if (parser->error == YAML_READER_ERROR)
        offset_mark(text, len, parser->problem_offset, &line, &col);
    return lasr_error(ctx, LASR_ERR_INPUT, "%s:%zu:%zu: YAML syntax error: %s%s%s", name, line, col,
                      parser->problem ? parser->problem : "unreadable", parser->context ? " " : "",
                      parser->context ? parser->context : "");
}

/* One pass over libyaml's events: syntax errors with their position, and the refusal
 * of anchors, aliases, tags and deep block nesting (see the banner). */
static int check_events(lasr_ctx *ctx, const char *text, size_t len, const char *name,
                        const lasr_yaml_kind *kind)
{
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser))
        return lasr_error(ctx, LASR_ERR_NOMEM, "%s: cannot initialise the YAML parser", name);
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    int rc = LASR_OK, depth = 0, done = 0;
    char shown[84];
    while (rc == LASR_OK && !done) {
        yaml_event_t ev;
        if (!yaml_parser_parse(&parser, &ev)) {
            rc = syntax_error(ctx, &parser, text, len, name);
            break;
        }
        size_t line = ev.start_mark.line + 1, col = ev.start_mark.column + 1;
        const yaml_char_t *anchor = NULL, *tag = NULL;
        switch (ev.type) {
        case YAML_ALIAS_EVENT:
            rc = lasr_error(ctx, LASR_ERR_INPUT, "%s:%zu:%zu: YAML aliases (*%s) are not supported in "
                            "%s: write the value out", name, line, col,
                            lasr_value_show((const char *)ev.data.alias.anchor, shown, sizeof shown),
                            kind->plural);
            break;
        case YAML_SCALAR_EVENT:
            anchor = ev.data.scalar.anchor;
            tag = ev.data.scalar.tag;
            break;
        case YAML_SEQUENCE_START_EVENT:
        case YAML_MAPPING_START_EVENT:
            anchor = ev.type == YAML_SEQUENCE_START_EVENT ? ev.data.sequence_start.anchor
                                                          : ev.data.mapping_start.anchor;
            tag = ev.type == YAML_SEQUENCE_START_EVENT ? ev.data.sequence_start.tag
                                                       : ev.data.mapping_start.tag;
            if (++depth > LASR_YAML_MAX_DEPTH)
                rc = lasr_error(ctx, LASR_ERR_INPUT, "%s:%zu:%zu: nesting deeper than %d levels", name,
                                line, col, LASR_YAML_MAX_DEPTH);
            break;
        case YAML_SEQUENCE_END_EVENT:
        case YAML_MAPPING_END_EVENT:
            depth--;
            break;
        case YAML_STREAM_END_EVENT:
            done = 1;
            break;
        default:
            break;
        }
        if (rc == LASR_OK && anchor)
            rc = lasr_error(ctx, LASR_ERR_INPUT, "%s:%zu:%zu: YAML anchors (&%s) are not supported in "
                            "%s: write each value out", name, line, col,
                            lasr_value_show((const char *)anchor, shown, sizeof shown), kind->plural);
        if (rc == LASR_OK && tag)
            rc = lasr_error(ctx, LASR_ERR_INPUT, "%s:%zu:%zu: YAML tags (%s) are not supported in "
                            "%s: the schema gives every key its type", name, line, col,
                            lasr_value_show((const char *)tag, shown, sizeof shown), kind->plural);
        yaml_event_delete(&ev);
    }
    yaml_parser_delete(&parser);
    return rc;
}

int lasr_yaml_parse(lasr_ctx *ctx, const char *text, size_t len, const char *name,
                    const lasr_yaml_kind *kind, yaml_document_t *doc)
{
    size_t line, col;
    if (len > LASR_YAML_MAX_BYTES)
        return lasr_error(ctx, LASR_ERR_INPUT, "%s:1:1: %s larger than %d bytes", name, kind->name,
                          LASR_YAML_MAX_BYTES);
    if (memchr(text, '\0', len))
        return lasr_error(ctx, LASR_ERR_INPUT, "%s:1:1: the file holds NUL bytes: not a YAML text file", name);
    if (too_deep(text, len, &line, &col))
        return lasr_error(ctx, LASR_ERR_INPUT, "%s:%zu:%zu: nesting deeper than %d levels", name, line,
                          col, LASR_YAML_MAX_DEPTH);
    int ev_rc = check_events(ctx, text, len, name, kind);
    if (ev_rc != LASR_OK)
        return ev_rc;
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser))
        return lasr_error(ctx, LASR_ERR_NOMEM, "%s: cannot initialise the YAML parser", name);
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, len);
    if (!yaml_parser_load(&parser, doc)) {
        int rc = syntax_error(ctx, &parser, text, len, name);
        yaml_parser_delete(&parser);
        return rc;
    }
    /* A second document in one file is ambiguous: reject it. */
    yaml_document_t extra;
    if (yaml_parser_load(&parser, &extra)) {
        int more = yaml_document_get_root_node(&extra) != NULL;
        size_t l2 = extra.start_mark.line + 1, c2 = extra.start_mark.column + 1;
        yaml_document_delete(&extra);
        if (more) {
            yaml_parser_delete(&parser);
            yaml_document_delete(doc);
            return lasr_error(ctx, LASR_ERR_INPUT,
                              "%s:%zu:%zu: only one YAML document per %s (a second one starts here)",
                              name, l2, c2, kind->file);
        }
    } else {
        int rc = syntax_error(ctx, &parser, text, len, name);
        yaml_parser_delete(&parser);
        yaml_document_delete(doc);
        return rc;
    }
    yaml_parser_delete(&parser);
    return LASR_OK;
}

int lasr_yaml_read_file(lasr_ctx *ctx, const char *path, const lasr_yaml_kind *kind, char **text,
                        size_t *len)
{
    *text = NULL;
    *len = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return lasr_error(ctx, LASR_ERR_INPUT, "%s: cannot open the %s: %s", path, kind->name, strerror(errno));
    char *buf = malloc(LASR_YAML_MAX_BYTES + 2);
    if (!buf) {
        fclose(f);
        return lasr_error(ctx, LASR_ERR_NOMEM, "out of memory");
    }
    size_t n = fread(buf, 1, LASR_YAML_MAX_BYTES + 1, f);
    int read_error = ferror(f);
    fclose(f);
    if (read_error) {
        free(buf);
        return lasr_error(ctx, LASR_ERR_INPUT, "%s: cannot read the %s (is it a folder?)", path, kind->name);
    }
    if (n > LASR_YAML_MAX_BYTES) {
        free(buf);
        return lasr_error(ctx, LASR_ERR_INPUT, "%s:1:1: %s larger than %d bytes", path, kind->name,
                          LASR_YAML_MAX_BYTES);
    }
    if (memchr(buf, '\0', n)) {
        free(buf);
        return lasr_error(ctx, LASR_ERR_INPUT, "%s:1:1: the file holds NUL bytes: not a YAML text file", path);
    }
    buf[n] = '\0';
    *text = buf;
    *len = n;
    return LASR_OK;
}
