// Classes that are not on the class path load with warnings: the variables hold any value, and
// only a step that needs the class fails, naming it.
import javax.vecmath.Point3d;
import edu.tufts.hrilab.fol.Symbol;

() = holdsAnyValue(org.example.Pose ?pose = "a pose") {
    Point3d !p = "any value at all";
    org.example.Pose !q;
    !q = op:newArrayList();
    op:add(!q, ?pose);
    op:log("info", "p=!p q=!q");
}

() = needsTheClass() {
    Point3d !p;
    try {
        !p = op:newObject("javax.vecmath.Point3d", 1.0, 2.0, 3.0);
    } catch (!why) {
        op:log("info", "!why");
        exit(FAIL, !why);
    }
}
