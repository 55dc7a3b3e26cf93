package io.goalmanager.testing;

import io.goalmanager.action.ActionStatus;
import io.goalmanager.execution.ContextRecord;
import io.goalmanager.fol.Fol;
import io.goalmanager.fol.FolParseException;
import io.goalmanager.fol.Predicate;
import io.goalmanager.fol.Symbol;
import io.goalmanager.fol.Variable;
import io.goalmanager.goal.GoalStatus;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * Assertions on one {@link GoalRun}, chained: {@code assertThat(run).failedWith(FAIL_PRECONDITIONS)
 * .failCondition("not(visible(mug))").doesNotBelieve("holding(self,mug)")}. Each failure message
 * says what was expected and shows the goal's report (context tree, {@code op:log} lines).
 */
public final class GoalRunAssert {
    private final GoalRun run;
    private String description;

    GoalRunAssert(GoalRun run) {
        this.run = run;
    }

    /** A text put first in every failure message of this chain. */
    public GoalRunAssert as(String description) {
        this.description = description;
        return this;
    }

    /** The goal SUCCEEDED. */
    public GoalRunAssert succeeded() {
        if (run.status() != GoalStatus.SUCCEEDED) {
            throw fail("expected goal " + run.id() + " " + run.goal() + " to succeed, but it " + how());
        }
        return this;
    }

    /** The goal FAILED (with any action status). */
    public GoalRunAssert failed() {
        if (run.status() != GoalStatus.FAILED) {
            throw fail("expected goal " + run.id() + " " + run.goal() + " to fail, but it " + how());
        }
        return this;
    }

    /** The goal FAILED and its action status is {@code status} ({@code FAIL_PRECONDITIONS}, ...). */
    public GoalRunAssert failedWith(ActionStatus status) {
        Objects.requireNonNull(status, "status");
        if (run.status() != GoalStatus.FAILED || run.actionStatus() != status) {
            throw fail("expected goal " + run.id() + " " + run.goal() + " to fail with " + status + ", but it " + how());
        }
        return this;
    }

    /** The goal was CANCELED. */
    public GoalRunAssert canceled() {
        if (run.status() != GoalStatus.CANCELED) {
            throw fail("expected goal " + run.id() + " " + run.goal() + " to be cancelled, but it " + how());
        }
        return this;
    }

    /** The goal's action status is {@code status}, whatever the goal's status. */
    public GoalRunAssert hasActionStatus(ActionStatus status) {
        if (run.actionStatus() != status) {
            throw fail("expected the action status of goal " + run.id() + " " + run.goal() + " to be " + status
                    + ", but it was " + run.actionStatus());
        }
        return this;
    }

    /**
     * The goal's fail condition is {@code condition}, compared in canonical text (spaces do not
     * matter): {@code failCondition("not(visible(mug))")}.
     */
    public GoalRunAssert failCondition(String condition) {
        String want = canonical(condition);
        String got = run.failCondition();
        if (got == null || !canonical(got).equals(want)) {
            throw fail("expected goal " + run.id() + " " + run.goal() + " to have the fail condition " + want
                    + ", but it " + (got == null ? "had none (it " + how() + ")" : "was " + got));
        }
        return this;
    }

    /** The goal's fail condition contains {@code text} (for conditions that hold messages). */
    public GoalRunAssert failConditionContains(String text) {
        String got = run.failCondition();
        if (got == null || !got.contains(text)) {
            throw fail("expected the fail condition of goal " + run.id() + " " + run.goal() + " to contain \""
                    + text + "\", but it " + (got == null ? "had none" : "was " + got));
        }
        return this;
    }

    /** {@code query} holds in the state the goal acted on (Prolog text: {@code holding(self,X)}). */
    public GoalRunAssert believes(String query) {
        if (!run.believes(query)) {
            throw fail("expected the belief to hold " + query + " after goal " + run.id() + " " + run.goal()
                    + ", but it does not" + sameFunctor(query));
        }
        return this;
    }

    /** {@code query} does not hold in the state the goal acted on. */
    public GoalRunAssert doesNotBelieve(String query) {
        if (run.believes(query)) {
            throw fail("expected the belief not to hold " + query + " after goal " + run.id() + " " + run.goal()
                    + ", but it does" + sameFunctor(query));
        }
        return this;
    }

    /** Some {@code op:log} line of the goal has exactly this message. */
    public GoalRunAssert logged(String message) {
        if (!run.messages().contains(message)) {
            throw fail("expected goal " + run.id() + " " + run.goal() + " to log \"" + message + "\", but it did not");
        }
        return this;
    }

    /**
     * Some action of the context tree was called as {@code call}, in canonical text with its
     * arguments bound and the actor first: {@code called("pickUp(self,mug)")}.
     */
    public GoalRunAssert called(String call) {
        String want = canonical(call);
        if (!calls(run.contextTree()).contains(want)) {
            throw fail("expected goal " + run.id() + " " + run.goal() + " to call " + want + ", but it did not");
        }
        return this;
    }

    /** No action of the context tree was called as {@code call}. */
    public GoalRunAssert didNotCall(String call) {
        String want = canonical(call);
        if (calls(run.contextTree()).contains(want)) {
            throw fail("expected goal " + run.id() + " " + run.goal() + " not to call " + want + ", but it did");
        }
        return this;
    }

    /** The run asserted on. */
    public GoalRun actual() {
        return run;
    }

    private static List<String> calls(ContextRecord r) {
        List<String> out = new ArrayList<>();
        collect(r, out);
        return out;
    }

    private static void collect(ContextRecord r, List<String> out) {
        for (ContextRecord c : r.getChildren()) {
            if (c.getKind() == ContextRecord.Kind.ACTION) {
                out.add(c.getText());
            }
            collect(c, out);
        }
    }

    private String how() {
        if (!run.ended()) {
            return "had not ended (" + run.status() + ")";
        }
        return switch (run.status()) {
            case SUCCEEDED -> "succeeded";
            case CANCELED -> "was cancelled";
            default -> run.status() + " with " + run.actionStatus()
                    + (run.failCondition() == null ? "" : " and the fail condition " + run.failCondition());
        };
    }

    /** What the belief holds for the query's functor, to show next to a failed belief check. */
    private String sameFunctor(String query) {
        try {
            Predicate p = Fol.parsePredicate(query);
            List<Symbol> vars = new ArrayList<>();
            for (int i = 0; i < p.getArgs().size(); i++) {
                vars.add(new Variable("V" + i));
            }
            Predicate all = new Predicate(p.getName(), vars);
            List<Map<Variable, Symbol>> found = run.state().query(all);
            if (found.isEmpty()) {
                return "; it holds no " + p.getName() + "/" + vars.size() + " at all";
            }
            List<String> facts = new ArrayList<>();
            for (Map<Variable, Symbol> b : found.subList(0, Math.min(found.size(), 10))) {
                facts.add(all.substitute(b).toString());
            }
            return "; it holds " + String.join(", ", facts) + (found.size() > 10 ? ", ..." : "");
        } catch (RuntimeException e) {
            return "";
        }
    }

    private static String canonical(String text) {
        try {
            return Fol.parse(text).toString();
        } catch (FolParseException e) {
            return text.trim();
        }
    }

    private AssertionError fail(String what) {
        String head = description == null ? what : "[" + description + "] " + what;
        return new AssertionError(head + "\n" + run.report());
    }
}
