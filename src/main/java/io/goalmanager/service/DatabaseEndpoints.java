package io.goalmanager.service;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.goalmanager.asl.AslProblem;
import io.goalmanager.asl.LoadResult;
import io.goalmanager.asl.ast.ActionDefinition;
import io.goalmanager.db.ActionEntry;

import java.io.IOException;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;

/** {@code GET /actions} (the Action Database) and {@code POST /scripts} (load ASL, with {@code -allowscripts}). */
final class DatabaseEndpoints {
    private final ServiceContext ctx;
    private final JsonViews views;
    private final AtomicLong scripts = new AtomicLong();

    DatabaseEndpoints(ServiceContext ctx, JsonViews views) {
        this.ctx = ctx;
        this.views = views;
    }

    /** {@code GET /actions[?name=N]}: every entry in load order. */
    void actions(Request r, List<String> args) {
        String name = r.param("name");
        ArrayNode a = ctx.json().createArrayNode();
        List<ActionEntry> entries = name == null ? ctx.gm().getActionDatabase().getEntries()
                : ctx.gm().getActionDatabase().getEntries(name);
        for (ActionEntry e : entries) {
            a.add(views.action(e));
        }
        r.json(200, a);
    }

    /**
     * {@code POST /scripts[?source=NAME]} with ASL text: 200 {@code {"loaded": [names]}}, or 400
     * {@code {"errors": [{"line","column","message"}]}} and nothing loaded. Posting under the same
     * source again replaces what that source loaded before. 403 unless the service allows scripts.
     */
    void load(Request r, List<String> args) throws IOException {
        checkScriptsAllowed();
        String source = r.param("source");
        if (source == null || source.isBlank()) {
            source = "http-script-" + scripts.incrementAndGet() + ".asl";
        } else if (source.length() > 200 || source.chars().anyMatch(Character::isISOControl)) {
            throw ApiError.badRequest("query parameter source must be a short name without control characters");
        }
        String text = r.text();
        LoadResult result = ctx.gm().loadScriptText(text, source);
        ObjectNode out = ctx.json().createObjectNode();
        out.put("source", source);
        if (!result.ok()) {
            List<AslProblem> errors = result.errors();
            out.put("error", source + ": " + errors.size() + (errors.size() == 1 ? " error" : " errors") + ", nothing loaded");
            problems(out.putArray("errors"), errors);
            problems(out.putArray("warnings"), result.warnings());
            r.json(400, out);
            return;
        }
        ArrayNode loaded = out.putArray("loaded");
        for (ActionDefinition d : result.definitions()) {
            loaded.add(d.name());
        }
        problems(out.putArray("warnings"), result.warnings());
        r.json(200, out);
    }

    /** 403 unless the service loads scripts; checked before the body is read. */
    void checkScriptsAllowed() {
        if (!ctx.config().allowScripts()) {
            throw new ApiError(403, "loading scripts over HTTP is disabled: start the Goal Manager with -allowscripts");
        }
    }

    private static void problems(ArrayNode into, List<AslProblem> problems) {
        for (AslProblem p : problems) {
            into.addObject().put("line", p.line()).put("column", p.column()).put("message", p.message());
        }
    }
}
