C     LONG NAMES: one feature, prints  name => value
      LONGNAME1 = 5
      TYPE 10, LONGNAME2
   10 FORMAT($LONGNM => $I5)
      STOP
      END
