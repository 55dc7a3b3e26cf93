package io.goalmanager.asl;

import io.goalmanager.asl.ast.ActionDefinition;

import java.util.List;

/**
 * Writes action definitions back as ASL text: loading the text again gives equal definitions.
 * Used by the editor's save and export.
 */
public final class AslWriter {
    private AslWriter() {
    }

    /** One definition as ASL text (types written by their full names, so no imports are needed). */
    public static String write(ActionDefinition definition) {
        throw new UnsupportedOperationException("AslWriter is not written yet");
    }

    /** A whole script file: the definitions one after the other. */
    public static String writeFile(List<ActionDefinition> definitions) {
        StringBuilder sb = new StringBuilder();
        for (ActionDefinition d : definitions) {
            if (sb.length() > 0) {
                sb.append('\n');
            }
            sb.append(write(d));
        }
        return sb.toString();
    }
}
