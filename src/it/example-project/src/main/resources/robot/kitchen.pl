on(table, mug).
on(table, plate).
