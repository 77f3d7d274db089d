# media {}, density {}, interior media, nimbus density extensions (owner: parse).
