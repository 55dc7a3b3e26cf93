package io.goalmanager.editor;

import io.goalmanager.asl.ValueText;
import io.goalmanager.asl.ast.ConditionAtom;
import io.goalmanager.asl.ast.ConditionClause;
import io.goalmanager.asl.ast.EffectSpec;
import io.goalmanager.asl.ast.Observability;
import io.goalmanager.asl.ast.Role;
import io.goalmanager.db.ActionEntry;
import io.goalmanager.fol.Predicate;

import javax.swing.tree.DefaultMutableTreeNode;
import javax.swing.tree.DefaultTreeModel;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Function;

/**
 * The Action Database as a tree: one node per source (script file, text loaded without a file,
 * Java component), its actions in load order, and under each action its roles, conditions,
 * effects, locks, observations and settings. Kept up to date one entry at a time
 * ({@link #entryAdded}, {@link #entryRemoved}) so that a view keeps what the user expanded.
 * A filter shows only the actions whose name (or source) holds the filter text.
 *
 * <p>Swing tree models belong to the event dispatch thread; the window calls this only there.
 */
final class ActionTreeModel extends DefaultTreeModel {
    /** What a node stands for. */
    enum Kind {
        ROOT, FILE, TEXT, COMPONENT, SCRIPT, PRIMITIVE, DESCRIPTION, ROLES, ROLE, CONDITIONS, CONDITION,
        EFFECTS, EFFECT, LOCKS, LOCK, OBSERVES, OBSERVE, SETTINGS;

        boolean isGroup() {
            return this == FILE || this == TEXT || this == COMPONENT;
        }

        boolean isAction() {
            return this == SCRIPT || this == PRIMITIVE;
        }
    }

    /**
     * The user object of every node.
     *
     * @param entry  the action (for an action node and its details), else null
     * @param source the source of the group (for every node under a group)
     */
    record Item(Kind kind, String text, String tooltip, ActionEntry entry, String source) {
        @Override
        public String toString() {
            return text;
        }
    }

    private final DefaultMutableTreeNode rootNode;
    private final List<ActionEntry> entries = new ArrayList<>();
    private final Map<ActionEntry, DefaultMutableTreeNode> nodes = new IdentityHashMap<>();
    private final Map<String, DefaultMutableTreeNode> groups = new HashMap<>();
    private final Function<String, String> fileLabel;
    private String filter = "";

    /** @param fileLabel the label of a script file's group, from its source (a path) */
    ActionTreeModel(Function<String, String> fileLabel) {
        super(new DefaultMutableTreeNode(new Item(Kind.ROOT, "Action Database", null, null, null)));
        this.rootNode = (DefaultMutableTreeNode) getRoot();
        this.fileLabel = fileLabel;
    }

    /** Shows exactly these entries (in this order); used at start and when the filter changes. */
    void setEntries(List<ActionEntry> all) {
        entries.clear();
        entries.addAll(all);
        rebuild();
    }

    /** Shows only actions whose name or source label holds {@code text} (any case); empty shows all. */
    void setFilter(String text) {
        String f = text == null ? "" : text.strip().toLowerCase(Locale.ROOT);
        if (!f.equals(filter)) {
            filter = f;
            rebuild();
        }
    }

    String getFilter() {
        return filter;
    }

    /** A new entry of the database: inserted under its group (made when missing), in load order. */
    void entryAdded(ActionEntry e) {
        if (nodes.containsKey(e)) {
            return;
        }
        entries.add(e);
        if (matches(e)) {
            insert(e, true);
        }
    }

    /** An entry gone from the database: its node goes, and its group when it was the last one. */
    void entryRemoved(ActionEntry e) {
        entries.remove(e);
        DefaultMutableTreeNode n = nodes.remove(e);
        if (n == null) {
            return;
        }
        DefaultMutableTreeNode group = (DefaultMutableTreeNode) n.getParent();
        removeNodeFromParent(n);
        if (group != null && group.getChildCount() == 0) {
            groups.values().remove(group);
            removeNodeFromParent(group);
        }
    }

    /** The node of an entry, or null when it is not shown. */
    DefaultMutableTreeNode nodeOf(ActionEntry e) {
        return nodes.get(e);
    }

    /** The group node of a source, or null. */
    DefaultMutableTreeNode groupOf(String source) {
        return groups.get(source);
    }

    /** The group nodes, in display order. */
    List<DefaultMutableTreeNode> groupNodes() {
        List<DefaultMutableTreeNode> out = new ArrayList<>();
        for (int i = 0; i < rootNode.getChildCount(); i++) {
            out.add((DefaultMutableTreeNode) rootNode.getChildAt(i));
        }
        return out;
    }

    /** The item of a tree node (as given to renderers and listeners), or null. */
    static Item item(Object node) {
        if (node instanceof DefaultMutableTreeNode && ((DefaultMutableTreeNode) node).getUserObject() instanceof Item) {
            return (Item) ((DefaultMutableTreeNode) node).getUserObject();
        }
        return null;
    }

    /** The entries of a group node, in display order. */
    static List<ActionEntry> entriesOf(DefaultMutableTreeNode group) {
        List<ActionEntry> out = new ArrayList<>();
        for (int i = 0; i < group.getChildCount(); i++) {
            Item it = item(group.getChildAt(i));
            if (it != null && it.entry() != null) {
                out.add(it.entry());
            }
        }
        return out;
    }

    // ------------------------------------------------------------------ building

    private void rebuild() {
        rootNode.removeAllChildren();
        nodes.clear();
        groups.clear();
        for (ActionEntry e : entries) {
            if (matches(e)) {
                insert(e, false);
            }
        }
        reload();
    }

    private boolean matches(ActionEntry e) {
        if (filter.isEmpty()) {
            return true;
        }
        return e.getName().toLowerCase(Locale.ROOT).contains(filter)
                || groupLabel(e).toLowerCase(Locale.ROOT).contains(filter);
    }

    private void insert(ActionEntry e, boolean fire) {
        DefaultMutableTreeNode group = groups.get(e.getSource());
        if (group == null) {
            group = new DefaultMutableTreeNode(groupItem(e));
            groups.put(e.getSource(), group);
            int at = groupIndex((Item) group.getUserObject());
            if (fire) {
                insertNodeInto(group, rootNode, at);
            } else {
                rootNode.insert(group, at);
            }
        }
        DefaultMutableTreeNode node = actionNode(e);
        nodes.put(e, node);
        int at = group.getChildCount();
        while (at > 0 && item(group.getChildAt(at - 1)).entry().getOrder() > e.getOrder()) {
            at--;
        }
        if (fire) {
            insertNodeInto(node, group, at);
        } else {
            group.insert(node, at);
        }
    }

    private int groupIndex(Item g) {
        Comparator<Item> order = Comparator.<Item>comparingInt(i -> i.kind().ordinal())
                .thenComparing(i -> i.text().toLowerCase(Locale.ROOT));
        int at = 0;
        while (at < rootNode.getChildCount() && order.compare(item(rootNode.getChildAt(at)), g) < 0) {
            at++;
        }
        return at;
    }

    private Item groupItem(ActionEntry e) {
        String s = e.getSource();
        if (e.isPrimitive()) {
            return new Item(Kind.COMPONENT, simpleName(s), "Java component " + s, null, s);
        }
        if (EditorWorkspace.fileOfSource(s).isPresent()) {
            return new Item(Kind.FILE, fileLabel.apply(s), "Script file " + s, null, s);
        }
        return new Item(Kind.TEXT, s, "Script text loaded without a file: " + s, null, s);
    }

    private String groupLabel(ActionEntry e) {
        DefaultMutableTreeNode g = groups.get(e.getSource());
        return g != null ? item(g).text() : groupItem(e).text();
    }

    private static String simpleName(String className) {
        int dot = className.lastIndexOf('.');
        return dot < 0 ? className : className.substring(dot + 1);
    }

    private DefaultMutableTreeNode actionNode(ActionEntry e) {
        String s = e.getSource();
        StringBuilder label = new StringBuilder(e.getName()).append('(');
        for (int i = 0; i < e.getInputs().size(); i++) {
            label.append(i == 0 ? "" : ", ").append(e.getInputs().get(i).name());
        }
        label.append(')');
        if (e.getAgent() != null) {
            label.append("  @").append(e.getAgent());
        }
        StringBuilder tip = new StringBuilder(e.isPrimitive() ? "Primitive " : "Script ").append(e.getSignature());
        if (e.getDescription() != null) {
            tip.append(" — ").append(e.getDescription());
        }
        tip.append(" (benefit ").append(e.getBenefit()).append(", cost ").append(e.getCost()).append(')');
        DefaultMutableTreeNode n = new DefaultMutableTreeNode(new Item(e.isPrimitive() ? Kind.PRIMITIVE : Kind.SCRIPT,
                label.toString(), tip.toString(), e, s));
        if (e.getDescription() != null) {
            n.add(leaf(Kind.DESCRIPTION, "\u201c" + e.getDescription() + "\u201d", e));
        }
        if (!e.getInputs().isEmpty() || !e.getReturns().isEmpty()) {
            DefaultMutableTreeNode roles = branch(Kind.ROLES, "roles", e);
            for (Role r : e.getInputs()) {
                roles.add(leaf(Kind.ROLE, "in   " + role(r), e));
            }
            for (Role r : e.getReturns()) {
                roles.add(leaf(Kind.ROLE, "out  " + role(r), e));
            }
            n.add(roles);
        }
        if (!e.getConditions().isEmpty()) {
            DefaultMutableTreeNode conds = branch(Kind.CONDITIONS, "conditions", e);
            for (ConditionClause c : e.getConditions()) {
                StringBuilder t = new StringBuilder();
                for (ConditionAtom a : c.options()) {
                    if (t.length() > 0) {
                        t.append("  or  ");
                    }
                    t.append(c.kind().name().toLowerCase(Locale.ROOT)).append(flag(a.observability()))
                            .append(": ").append(a.predicate());
                }
                conds.add(leaf(Kind.CONDITION, t.toString(), e));
            }
            n.add(conds);
        }
        if (!e.getEffects().isEmpty()) {
            DefaultMutableTreeNode effs = branch(Kind.EFFECTS, "effects", e);
            for (EffectSpec f : e.getEffects()) {
                effs.add(leaf(Kind.EFFECT, f.type().name().toLowerCase(Locale.ROOT) + flag(f.observability()) + ": "
                        + f.predicate() + (f.sideEffect() ? "  (side effect)" : ""), e));
            }
            n.add(effs);
        }
        if (!e.getLocks().isEmpty()) {
            DefaultMutableTreeNode locks = branch(Kind.LOCKS, "locks", e);
            for (String l : e.getLocks()) {
                locks.add(leaf(Kind.LOCK, l, e));
            }
            n.add(locks);
        }
        if (!e.getObserves().isEmpty()) {
            DefaultMutableTreeNode obs = branch(Kind.OBSERVES, "observes", e);
            for (Predicate p : e.getObserves()) {
                obs.add(leaf(Kind.OBSERVE, p.toString(), e));
            }
            n.add(obs);
        }
        String settings = settings(e);
        if (!settings.isEmpty()) {
            n.add(leaf(Kind.SETTINGS, settings, e));
        }
        return n;
    }

    private static DefaultMutableTreeNode branch(Kind kind, String text, ActionEntry e) {
        return new DefaultMutableTreeNode(new Item(kind, text, null, e, e.getSource()));
    }

    private static DefaultMutableTreeNode leaf(Kind kind, String text, ActionEntry e) {
        return new DefaultMutableTreeNode(new Item(kind, text, null, e, e.getSource()), false);
    }

    private static String flag(Observability o) {
        return o == Observability.OBSERVE ? " obs" : o == Observability.INFER ? " infer" : "";
    }

    /** {@code Symbol ?to}, {@code int ?n = 3}, {@code Symbol ?obj:physobj}. */
    static String role(Role r) {
        StringBuilder sb = new StringBuilder(r.type().toString()).append(' ').append(r.name());
        if (r.semanticType() != null) {
            sb.append(':').append(r.semanticType());
        }
        if (r.defaultValue() != null) {
            sb.append(" = ").append(ValueText.of(r.defaultValue(), true));
        }
        return sb.toString();
    }

    private static String settings(ActionEntry e) {
        List<String> parts = new ArrayList<>();
        if (e.getBenefit() != 0.0) {
            parts.add("benefit " + e.getBenefit());
        }
        if (e.getCost() != 0.0) {
            parts.add("cost " + e.getCost());
        }
        if (e.getTimeout() != 0L) {
            parts.add("timeout " + e.getTimeout() + " ms");
        }
        if (e.getMinUrgency() != 0.0 || e.getMaxUrgency() != 1.0) {
            parts.add("urgency " + e.getMinUrgency() + "–" + e.getMaxUrgency());
        }
        if (!e.getHooks().isEmpty()) {
            parts.add(e.getHooks().size() + " interrupt hook" + (e.getHooks().size() == 1 ? "" : "s"));
        }
        return String.join(" · ", parts);
    }
}
