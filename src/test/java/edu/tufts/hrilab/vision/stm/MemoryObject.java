package edu.tufts.hrilab.vision.stm;

import io.goalmanager.fol.Term;
import io.goalmanager.fol.Variable;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * A stand-in, written for this project's tests, for a class of DIARC's vision component that
 * DIARC's ASL test scripts create and call: a user's own class, supplied on the class path as a
 * user would. It has the methods those scripts call and nothing of the real one.
 */
public class MemoryObject {
    private Variable variable;
    private final double[] direction = new double[3];
    private long tokenId;
    private long typeId = 7;
    private final Map<Term, Float> descriptors = new LinkedHashMap<>();

    public void setVariable(Variable variable) {
        this.variable = variable;
    }

    public void setDirection(double x, double y, double z) {
        direction[0] = x;
        direction[1] = y;
        direction[2] = z;
    }

    public void setTokenId(long tokenId) {
        this.tokenId = tokenId;
    }

    public long getTypeId() {
        return typeId;
    }

    /** Kept instead of printed, as a test's output belongs to its assertions. */
    private volatile String printedSceneGraph;

    public void printSceneGraph() {
        printedSceneGraph = "MemoryObject scene graph: " + this;
    }

    /** What the last {@link #printSceneGraph} would have printed, or null. */
    public String printedSceneGraph() {
        return printedSceneGraph;
    }

    public void addDescriptor(Term descriptor, float confidence) {
        descriptors.put(descriptor, confidence);
    }

    public boolean containsDescriptor(Term descriptor) {
        return descriptors.containsKey(descriptor);
    }

    public static double roundToXDigits(double value, int digits) {
        double scale = Math.pow(10, digits);
        return Math.round(value * scale) / scale;
    }

    @Override
    public String toString() {
        return "memoryObject(" + variable + "," + tokenId + "," + descriptors.keySet() + ")";
    }
}
