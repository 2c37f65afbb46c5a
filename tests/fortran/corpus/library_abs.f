C     LIBRARY ABS: one feature, prints  name => value
      X = ABS(-2.5)
      I = IABS(-7)
      TYPE 10, X, I
   10 FORMAT($ABS => $F10.4,I5)
      STOP
      END
