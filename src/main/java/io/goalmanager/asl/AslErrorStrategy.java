package io.goalmanager.asl;

import org.antlr.v4.runtime.DefaultErrorStrategy;
import org.antlr.v4.runtime.Parser;
import org.antlr.v4.runtime.RecognitionException;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.atn.ATN;
import org.antlr.v4.runtime.atn.ATNState;
import org.antlr.v4.runtime.atn.AtomTransition;
import org.antlr.v4.runtime.atn.RuleStopState;
import org.antlr.v4.runtime.atn.RuleTransition;
import org.antlr.v4.runtime.atn.SetTransition;
import org.antlr.v4.runtime.atn.Transition;
import org.antlr.v4.runtime.misc.IntervalSet;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.HashSet;
import java.util.Set;

/**
 * ANTLR's default recovery, except in front of an optional part: {@code pre p();} (a missing
 * colon after an optional observability flag) is reported as "missing ':'" and parsing goes on,
 * where the default strategy gives up on the whole condition and the rest of the file echoes the
 * error.
 */
final class AslErrorStrategy extends DefaultErrorStrategy {

    @Override
    public void sync(Parser recognizer) throws RecognitionException {
        if (!inErrorRecoveryMode(recognizer)) {
            ATN atn = recognizer.getInterpreter().atn;
            ATNState s = atn.states.get(recognizer.getState());
            if (recognizer.getContext() instanceof ASLParser.ScriptContext) {
                int la = recognizer.getInputStream().LA(1);
                if (la != Token.EOF && !atn.nextTokens(s).contains(la)) {
                    // stray text between actions: report it once and go on with the next action
                    // header, a '(' at the start of a line, instead of parsing the text as actions
                    reportUnwantedToken(recognizer);
                    while (recognizer.getInputStream().LA(1) != Token.EOF && !atLineStartParen(recognizer.getCurrentToken())) {
                        recognizer.consume();
                    }
                    return;
                }
            }
            if (s.getStateType() == ATNState.BLOCK_START) {
                int la = recognizer.getInputStream().LA(1);
                IntervalSet next = atn.nextTokens(s);
                if (!next.contains(la) && !next.contains(Token.EPSILON) && fitsAfterOneMissingToken(recognizer, atn, s, la)) {
                    return; // the match after the block reports the missing token and conjures it up
                }
            }
        }
        super.sync(recognizer);
    }

    private static boolean atLineStartParen(Token t) {
        return t.getType() == ASLLexer.LPAREN && t.getCharPositionInLine() == 0;
    }

    /** True when {@code la} could come right after one token that is reachable from {@code s} in this rule. */
    private static boolean fitsAfterOneMissingToken(Parser p, ATN atn, ATNState s, int la) {
        Deque<ATNState> work = new ArrayDeque<>();
        Set<Integer> seen = new HashSet<>();
        work.push(s);
        while (!work.isEmpty()) {
            ATNState st = work.pop();
            if (!seen.add(st.stateNumber) || st instanceof RuleStopState) {
                continue; // beyond the rule's end lie all its callers: not a single missing token
            }
            for (int i = 0; i < st.getNumberOfTransitions(); i++) {
                Transition t = st.transition(i);
                if (t instanceof RuleTransition) {
                    continue;
                }
                if (t.isEpsilon()) {
                    work.push(t.target);
                } else if ((t instanceof AtomTransition || t instanceof SetTransition)
                        && atn.nextTokens(t.target, p.getContext()).contains(la)) {
                    return true;
                }
            }
        }
        return false;
    }
}
