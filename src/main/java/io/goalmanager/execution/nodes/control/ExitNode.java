package io.goalmanager.execution.nodes.control;

import io.goalmanager.asl.ast.Pos;
import io.goalmanager.execution.ActionContext;
import io.goalmanager.execution.ActionFailure;
import io.goalmanager.execution.ExprNode;
import io.goalmanager.execution.StmtNode;
import io.goalmanager.execution.Values;
import io.goalmanager.fol.Justification;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Term;
import io.goalmanager.goal.ActionStatus;

/** exit(STATUS, condition). */
public final class ExitNode extends StmtNode {
    private final ExprNode status;
    private final ExprNode condition;

    /** Both may be null (status FAIL, no condition). */
    public ExitNode(ExprNode status, ExprNode condition, Pos pos) {
        super(pos);
        this.status = status;
        this.condition = condition;
    }

    @Override
    public void exec(ActionContext ctx) {
        ActionStatus s = ActionStatus.FAIL;
        if (status != null) {
            Object v = single(status.eval(ctx));
            s = v instanceof ActionStatus ? (ActionStatus) v : ActionStatus.byName(Values.print(v));
            if (s == null) {
                throw failure("unknownStatus", Values.toSymbol(v));
            }
        }
        Term cond = null;
        if (condition != null) {
            Object c = single(condition.eval(ctx));
            if (c instanceof Justification) {
                cond = ((Justification) c).toFailCondition(); // DIARC scripts exit with one
            } else if (c != null) {
                Symbol sym = Values.toSymbol(c);
                cond = sym instanceof Term ? (Term) sym : new Predicate(sym.getName());
            }
        }
        if (s != ActionStatus.SUCCESS) {
            // a failing exit is a failure raised here: an enclosing try of the same script can catch it
            throw new ActionFailure(s, cond);
        }
        throw exit(s, cond);
    }
}
