package io.goalmanager.execution.nodes.control;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;
import io.goalmanager.execution.Values;
import io.goalmanager.fol.Term;

import java.lang.reflect.Array;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;

/** foreach (!x : collection): lists, sets, maps (their entries), arrays. */
public final class ForeachNode extends StmtNode {
    private final int slot;
    private final ExprNode collection;
    private final StmtNode body;

    public ForeachNode(int slot, ExprNode collection, StmtNode body, Pos pos) {
        super(pos);
        this.slot = slot;
        this.collection = collection;
        this.body = body;
    }

    @Override
    public void exec(ActionContext ctx) {
        Object c = single(collection.eval(ctx));
        Iterator<?> it;
        if (c instanceof Iterable) {
            // a snapshot: the body may change the collection
            List<Object> copy = new ArrayList<>();
            for (Object o : (Iterable<?>) c) {
                copy.add(o);
            }
            it = copy.iterator();
        } else if (c instanceof Map) {
            it = new ArrayList<Object>(((Map<?, ?>) c).entrySet()).iterator();
        } else if (c != null && c.getClass().isArray()) {
            List<Object> copy = new ArrayList<>();
            for (int i = 0; i < Array.getLength(c); i++) {
                copy.add(Array.get(c, i));
            }
            it = copy.iterator();
        } else if (c instanceof Term) {
            it = ((Term) c).getArgs().iterator();
        } else {
            throw failure("notACollection", Values.toSymbol(c));
        }
        while (it.hasNext()) {
            checkpoint(ctx);
            store(ctx, slot, it.next());
            body.exec(ctx);
        }
    }
}
