% The flat of household.asl: hall, kitchen, bedroom; door d1 between hall and kitchen,
% door d2 between hall and bedroom; both closed. A rule makes the doors work both ways.
connects_(d1, hall, kitchen).
connects_(d2, hall, bedroom).
connects(D, A, B) :- connects_(D, A, B).
connects(D, A, B) :- connects_(D, B, A).
closed(d1).
closed(d2).
at(self, hall).
handsFree(self).
in(mug, kitchen).
in(book, bedroom).
