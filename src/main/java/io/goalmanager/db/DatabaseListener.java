package io.goalmanager.db;

/** Told when entries come and go (the editor and the service show the database live). */
public interface DatabaseListener {
    void entryAdded(ActionEntry entry);

    void entryRemoved(ActionEntry entry);
}
